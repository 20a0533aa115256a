# generated world hard-1-187 (rover_bringup.worlds)
scenario:
  name: hard-1-187
  seed: 1200511491
  start:
  - 2.4165
  - 3.844
  - -1.125457
  goal:
  - 4.6393
  - -0.8129
  duration_s: 429.6
  rough_regions:
  - x_m: 4.3659
    y_m: 0.3928
    radius_m: 0.5354
    strength_c_c: 1.5917
    sharpness_l_c: 40.0
  - x_m: 3.3391
    y_m: 1.7162
    radius_m: 0.5885
    strength_c_c: 2.4438
    sharpness_l_c: 40.0
  landmarks:
  - - 0.336
    - 3.7822
  - - 4.6274
    - 4.897
  - - 3.6824
    - -1.6003
  - - 2.1341
    - 1.0922
  - - 5.3677
    - -0.209
