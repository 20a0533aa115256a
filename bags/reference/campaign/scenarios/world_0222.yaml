# generated world standard-1-222 (rover_bringup.worlds)
scenario:
  name: standard-1-222
  seed: 319501640
  start:
  - 4.5955
  - 7.5657
  - -1.691013
  goal:
  - 3.7307
  - 0.4061
  duration_s: 552.7
  rough_regions:
  - x_m: 3.6527
    y_m: 1.8087
    radius_m: 0.6745
    strength_c_c: 2.1382
    sharpness_l_c: 40.0
  landmarks:
  - - 3.2112
    - 8.6871
  - - 4.6809
    - 0.5481
  - - 3.3161
    - 5.5025
  - - 2.5876
    - -0.3839
  - - 6.1276
    - 4.1225
  - - 5.3188
    - 2.7077
  - - 5.9379
    - 8.3005
  - - 5.3892
    - 6.2968
