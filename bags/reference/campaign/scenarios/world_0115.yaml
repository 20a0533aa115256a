# generated world hard-1-115 (rover_bringup.worlds)
scenario:
  name: hard-1-115
  seed: 104281616
  start:
  - 2.5463
  - 3.1662
  - -1.537985
  goal:
  - -4.1366
  - 0.3746
  duration_s: 554.6
  rough_regions:
  - x_m: -2.4252
    y_m: 1.1074
    radius_m: 0.3601
    strength_c_c: 2.3108
    sharpness_l_c: 40.0
  landmarks:
  - - -3.7704
    - -0.791
  - - 1.7495
    - 1.0756
  - - -0.7068
    - -0.3179
  - - 2.5771
    - 2.2124
  - - 1.2074
    - 1.806
  - - -4.3498
    - 1.299
  - - 2.6496
    - 3.966
  - - 0.1182
    - 1.0868
  - - 3.1769
    - 1.8315
  - - 0.9033
    - 4.8935
