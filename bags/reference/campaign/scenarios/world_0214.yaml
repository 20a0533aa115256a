# generated world standard-1-214 (rover_bringup.worlds)
scenario:
  name: standard-1-214
  seed: 1192030868
  start:
  - 7.169
  - 0.3508
  - 1.844134
  goal:
  - 8.6155
  - 4.6741
  duration_s: 393.5
  rough_regions:
  - x_m: 8.0327
    y_m: 3.1337
    radius_m: 0.3235
    strength_c_c: 2.4605
    sharpness_l_c: 40.0
  landmarks:
  - - 7.1229
    - 2.94
  - - 5.2761
    - 1.3189
  - - 6.3358
    - 1.2935
