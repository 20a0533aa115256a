# generated world hard-1-111 (rover_bringup.worlds)
scenario:
  name: hard-1-111
  seed: 1518484939
  start:
  - 9.2039
  - 3.008
  - -1.031429
  goal:
  - 2.9581
  - -3.7324
  duration_s: 671.4
  rough_regions:
  - x_m: 4.022
    y_m: -2.6534
    radius_m: 0.3198
    strength_c_c: 2.1052
    sharpness_l_c: 40.0
  - x_m: 7.3663
    y_m: 1.006
    radius_m: 0.6794
    strength_c_c: 2.3717
    sharpness_l_c: 40.0
  landmarks:
  - - 9.6803
    - 0.3646
  - - 6.9364
    - 3.0428
  - - 4.7827
    - 0.9736
  - - 2.3815
    - -1.7402
  - - 4.7338
    - -4.3188
  - - 8.2129
    - -0.7284
  - - 4.2138
    - -0.9326
