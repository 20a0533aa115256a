# generated world standard-1-96 (rover_bringup.worlds)
scenario:
  name: standard-1-96
  seed: 1345290272
  start:
  - 8.3088
  - 1.9377
  - -1.092076
  goal:
  - 10.4858
  - -2.257
  duration_s: 403.6
  rough_regions:
  - x_m: 9.8411
    y_m: -1.2682
    radius_m: 0.4748
    strength_c_c: 1.3333
    sharpness_l_c: 40.0
  - x_m: 9.344
    y_m: 0.4188
    radius_m: 0.4462
    strength_c_c: 2.0835
    sharpness_l_c: 40.0
  landmarks:
  - - 9.7885
    - 0.9455
  - - 11.5355
    - -1.8848
  - - 8.7865
    - -2.6538
  - - 10.8331
    - -0.0295
  - - 8.4356
    - -2.2413
  - - 11.1454
    - -0.4426
