# generated world standard-1-74 (rover_bringup.worlds)
scenario:
  name: standard-1-74
  seed: 2061989602
  start:
  - 4.084
  - 7.5917
  - -2.439508
  goal:
  - -2.0383
  - 2.413
  duration_s: 601.1
  rough_regions:
  - x_m: 0.2661
    y_m: 3.9237
    radius_m: 0.702
    strength_c_c: 1.715
    sharpness_l_c: 40.0
  - x_m: 2.1152
    y_m: 5.6212
    radius_m: 0.6133
    strength_c_c: 2.1379
    sharpness_l_c: 40.0
  landmarks:
  - - 2.1313
    - 4.2892
  - - -3.3745
    - 4.1007
  - - 2.381
    - 7.791
  - - -0.1892
    - 1.6023
  - - -0.1084
    - 3.1617
  - - -1.8909
    - 3.7324
  - - 3.4974
    - 5.8302
  - - 1.6844
    - 4.7677
  - - -0.0838
    - 5.4113
