# generated world standard-1-248 (rover_bringup.worlds)
scenario:
  name: standard-1-248
  seed: 1913642605
  start:
  - 6.4081
  - 1.4509
  - -2.814275
  goal:
  - 2.255
  - -0.3072
  duration_s: 390.6
  rough_regions:
  - x_m: 5.3991
    y_m: 0.7404
    radius_m: 0.4742
    strength_c_c: 2.1348
    sharpness_l_c: 40.0
  - x_m: 3.5787
    y_m: 0.3547
    radius_m: 0.864
    strength_c_c: 1.5522
    sharpness_l_c: 40.0
  landmarks:
  - - 5.416
    - 3.6007
  - - 2.6302
    - -2.2066
  - - 1.8277
    - 2.0828
  - - 4.9562
    - 2.3465
  - - 3.0962
    - 2.6986
  - - 4.0521
    - -1.3693
