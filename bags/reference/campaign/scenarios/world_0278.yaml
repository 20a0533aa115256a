# generated world standard-1-278 (rover_bringup.worlds)
scenario:
  name: standard-1-278
  seed: 486742996
  start:
  - 0.4058
  - 6.3144
  - 1.379211
  goal:
  - -1.0561
  - 14.7514
  duration_s: 633.8
  rough_regions:
  - x_m: -0.9554
    y_m: 13.2078
    radius_m: 0.6457
    strength_c_c: 1.8743
    sharpness_l_c: 40.0
  - x_m: 0.0557
    y_m: 8.4529
    radius_m: 0.5753
    strength_c_c: 2.4055
    sharpness_l_c: 40.0
  - x_m: -0.28
    y_m: 10.337
    radius_m: 0.7591
    strength_c_c: 2.0241
    sharpness_l_c: 40.0
  landmarks:
  - - -0.5629
    - 5.132
  - - -2.6991
    - 15.0268
  - - -2.0366
    - 13.5049
  - - -0.0717
    - 14.5271
  - - 2.357
    - 8.9132
  - - 1.3003
    - 9.1902
  - - -2.6161
    - 14.4881
  - - -2.257
    - 10.6997
  - - 1.4892
    - 10.6834
