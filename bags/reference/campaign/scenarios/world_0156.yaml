# generated world standard-1-156 (rover_bringup.worlds)
scenario:
  name: standard-1-156
  seed: 753681773
  start:
  - 0.1376
  - 1.2764
  - -2.563646
  goal:
  - -3.4683
  - 4.317
  duration_s: 403.0
  rough_regions:
  - x_m: -2.5232
    y_m: 3.6757
    radius_m: 0.7919
    strength_c_c: 2.0262
    sharpness_l_c: 40.0
  - x_m: -1.0823
    y_m: 2.1192
    radius_m: 0.4208
    strength_c_c: 2.1363
    sharpness_l_c: 40.0
  landmarks:
  - - -0.3536
    - 4.9012
  - - -3.3098
    - 2.193
  - - 1.591
    - 2.2948
  - - -4.0311
    - 3.6469
