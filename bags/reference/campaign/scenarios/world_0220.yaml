# generated world standard-1-220 (rover_bringup.worlds)
scenario:
  name: standard-1-220
  seed: 955683451
  start:
  - 6.6837
  - 8.3172
  - -1.900415
  goal:
  - 7.9741
  - 1.7693
  duration_s: 520.4
  rough_regions:
  - x_m: 7.1626
    y_m: 5.4709
    radius_m: 0.5024
    strength_c_c: 1.6166
    sharpness_l_c: 40.0
  - x_m: 7.961
    y_m: 3.7323
    radius_m: 0.6568
    strength_c_c: 1.2429
    sharpness_l_c: 40.0
  landmarks:
  - - 9.2163
    - 1.8257
  - - 4.952
    - 5.1708
  - - 8.3453
    - 4.1441
  - - 5.2533
    - 7.016
  - - 8.7512
    - 5.7736
  - - 9.7477
    - 4.6334
  - - 10.3362
    - 2.3267
  - - 7.3086
    - 8.3242
