# generated world standard-1-110 (rover_bringup.worlds)
scenario:
  name: standard-1-110
  seed: 1331391040
  start:
  - 3.2582
  - 7.4675
  - -0.626333
  goal:
  - 9.4484
  - 2.9888
  duration_s: 578.4
  rough_regions:
  - x_m: 7.6368
    y_m: 4.2307
    radius_m: 0.4663
    strength_c_c: 2.0345
    sharpness_l_c: 40.0
  - x_m: 6.2713
    y_m: 5.5155
    radius_m: 0.5593
    strength_c_c: 1.6052
    sharpness_l_c: 40.0
  landmarks:
  - - 5.8259
    - 7.3172
  - - 2.6961
    - 6.3729
  - - 7.2163
    - 2.2378
