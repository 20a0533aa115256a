# generated world standard-1-114 (rover_bringup.worlds)
scenario:
  name: standard-1-114
  seed: 180196604
  start:
  - 5.2197
  - 1.9196
  - -2.370291
  goal:
  - -0.404
  - -4.9975
  duration_s: 654.9
  rough_regions:
  - x_m: 0.1726
    y_m: -3.6263
    radius_m: 0.7183
    strength_c_c: 1.8806
    sharpness_l_c: 40.0
  landmarks:
  - - 4.9023
    - 0.3098
  - - 1.3308
    - -0.8407
  - - 4.1198
    - -0.6672
  - - 5.365
    - 0.988
  - - -2.0203
    - -3.2352
  - - 0.3576
    - -6.0909
  - - 4.2858
    - -0.9058
  - - 4.3998
    - 3.2109
  - - -1.2002
    - -3.8062
