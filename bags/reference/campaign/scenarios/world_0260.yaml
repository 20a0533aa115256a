# generated world standard-1-260 (rover_bringup.worlds)
scenario:
  name: standard-1-260
  seed: 1868535508
  start:
  - 4.8197
  - 1.7911
  - -2.264294
  goal:
  - 9.4675
  - -5.2524
  duration_s: 626.3
  rough_regions:
  - x_m: 8.8262
    y_m: -3.959
    radius_m: 0.8476
    strength_c_c: 1.2228
    sharpness_l_c: 40.0
  - x_m: 6.7116
    y_m: -0.664
    radius_m: 0.6007
    strength_c_c: 1.7304
    sharpness_l_c: 40.0
  landmarks:
  - - 5.5457
    - -1.8037
  - - 5.2858
    - 2.3188
  - - 8.6779
    - -2.8602
  - - 6.3068
    - -4.9997
  - - 5.1389
    - -1.1302
  - - 7.0191
    - -4.5985
