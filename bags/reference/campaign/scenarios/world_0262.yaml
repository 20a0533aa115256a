# generated world standard-1-262 (rover_bringup.worlds)
scenario:
  name: standard-1-262
  seed: 157507996
  start:
  - 1.1361
  - 8.1089
  - -2.563119
  goal:
  - -2.9057
  - 2.4243
  duration_s: 538.5
  rough_regions:
  - x_m: -2.2573
    y_m: 3.7122
    radius_m: 0.5571
    strength_c_c: 1.5751
    sharpness_l_c: 40.0
  landmarks:
  - - 0.55
    - 8.7236
  - - -0.3217
    - 2.9205
  - - 0.0023
    - 8.7605
  - - 0.8011
    - 6.1065
  - - -1.9925
    - 4.8517
