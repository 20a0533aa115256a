# generated world hard-1-223 (rover_bringup.worlds)
scenario:
  name: hard-1-223
  seed: 696488454
  start:
  - 5.4612
  - 0.9189
  - -2.593528
  goal:
  - -0.7795
  - -1.9827
  duration_s: 532.9
  rough_regions:
  - x_m: 4.1096
    y_m: -0.0425
    radius_m: 0.5429
    strength_c_c: 2.0257
    sharpness_l_c: 40.0
  - x_m: 2.173
    y_m: -0.6667
    radius_m: 0.3901
    strength_c_c: 1.2949
    sharpness_l_c: 40.0
  landmarks:
  - - -0.3755
    - 0.1525
  - - 4.8476
    - 2.8055
  - - 3.8709
    - -1.9257
  - - 5.4143
    - -0.3188
  - - -0.9216
    - -3.4438
  - - 4.5891
    - -1.9096
  - - -2.0195
    - -0.5613
  - - -0.4964
    - 0.0204
  - - 5.3138
    - 3.4351
