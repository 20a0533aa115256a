# generated world hard-1-91 (rover_bringup.worlds)
scenario:
  name: hard-1-91
  seed: 1287865330
  start:
  - 4.1333
  - 6.1655
  - 0.754278
  goal:
  - 0.9328
  - 14.0918
  duration_s: 632.9
  rough_regions:
  - x_m: 1.8481
    y_m: 11.846
    radius_m: 0.4897
    strength_c_c: 1.8279
    sharpness_l_c: 40.0
  - x_m: 1.4705
    y_m: 13.1221
    radius_m: 0.3369
    strength_c_c: 1.3868
    sharpness_l_c: 40.0
  landmarks:
  - - 4.8206
    - 9.3972
  - - 3.4694
    - 14.0312
  - - 1.9737
    - 15.5702
  - - 0.6822
    - 9.0624
  - - 5.3844
    - 9.257
  - - 3.2647
    - 10.4789
