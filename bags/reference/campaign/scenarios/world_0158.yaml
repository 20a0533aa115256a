# generated world standard-1-158 (rover_bringup.worlds)
scenario:
  name: standard-1-158
  seed: 1102195198
  start:
  - 7.7078
  - 3.5531
  - 0.041966
  goal:
  - 15.8596
  - 4.8608
  duration_s: 615.4
  rough_regions:
  - x_m: 12.529
    y_m: 4.2351
    radius_m: 0.3348
    strength_c_c: 1.762
    sharpness_l_c: 40.0
  - x_m: 11.4577
    y_m: 4.1186
    radius_m: 0.3781
    strength_c_c: 1.6569
    sharpness_l_c: 40.0
  landmarks:
  - - 12.2422
    - 6.1531
  - - 15.5398
    - 3.2674
  - - 10.3742
    - 3.3304
  - - 12.5671
    - 3.5405
  - - 10.8403
    - 5.8043
  - - 16.7948
    - 4.217
  - - 14.8979
    - 4.0468
