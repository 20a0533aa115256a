# generated world standard-1-296 (rover_bringup.worlds)
scenario:
  name: standard-1-296
  seed: 262674370
  start:
  - 7.0367
  - 8.8581
  - 0.342518
  goal:
  - 6.3189
  - 14.7445
  duration_s: 475.8
  rough_regions:
  - x_m: 6.6117
    y_m: 13.5226
    radius_m: 0.8939
    strength_c_c: 2.449
    sharpness_l_c: 40.0
  - x_m: 7.07
    y_m: 10.609
    radius_m: 0.6553
    strength_c_c: 2.296
    sharpness_l_c: 40.0
  landmarks:
  - - 7.6024
    - 12.0347
  - - 8.1344
    - 10.0973
  - - 5.7572
    - 11.185
  - - 6.3086
    - 9.4077
  - - 4.1924
    - 12.9106
  - - 5.0515
    - 9.7383
