# generated world standard-1-72 (rover_bringup.worlds)
scenario:
  name: standard-1-72
  seed: 1297929726
  start:
  - 3.0459
  - 3.7169
  - 2.016062
  goal:
  - -2.9367
  - 2.4963
  duration_s: 486.4
  rough_regions:
  - x_m: -0.4563
    y_m: 2.7495
    radius_m: 0.5118
    strength_c_c: 1.654
    sharpness_l_c: 40.0
  landmarks:
  - - 3.9738
    - 1.674
  - - 2.1938
    - 1.7438
  - - -1.1057
    - 4.5151
  - - -3.6114
    - 1.4301
  - - 0.6856
    - 5.7187
  - - -2.8972
    - 1.0345
  - - 3.9343
    - 3.2774
