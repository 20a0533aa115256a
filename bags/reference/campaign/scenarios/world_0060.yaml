# generated world standard-1-60 (rover_bringup.worlds)
scenario:
  name: standard-1-60
  seed: 2066254937
  start:
  - 7.3121
  - 2.2505
  - 1.578183
  goal:
  - 7.2623
  - 8.9904
  duration_s: 524.4
  rough_regions:
  - x_m: 7.3457
    y_m: 3.5092
    radius_m: 0.71
    strength_c_c: 2.1915
    sharpness_l_c: 40.0
  - x_m: 7.5394
    y_m: 5.3378
    radius_m: 0.6927
    strength_c_c: 1.4126
    sharpness_l_c: 40.0
  landmarks:
  - - 5.7626
    - 4.0588
  - - 4.9397
    - 7.8277
  - - 8.5693
    - 3.9327
  - - 4.9455
    - 7.2753
  - - 8.2286
    - 6.5809
  - - 5.3021
    - 9.6845
  - - 7.95
    - 8.0811
