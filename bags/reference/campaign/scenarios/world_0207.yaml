# generated world hard-1-207 (rover_bringup.worlds)
scenario:
  name: hard-1-207
  seed: 1147010602
  start:
  - 6.2452
  - 2.7609
  - 2.741845
  goal:
  - 2.1564
  - 0.7392
  duration_s: 393.7
  rough_regions:
  - x_m: 4.8941
    y_m: 2.2685
    radius_m: 0.3348
    strength_c_c: 1.2319
    sharpness_l_c: 40.0
  landmarks:
  - - 2.5176
    - 3.2377
  - - 3.3915
    - 3.4774
  - - 4.0043
    - 0.5256
  - - 0.7717
    - 1.7394
  - - 3.7945
    - 0.1905
  - - 5.8153
    - 1.0591
  - - 7.4224
    - 0.81
  - - 1.4037
    - 2.904
  - - 2.282
    - -0.4411
  - - 3.7865
    - -1.0661
  - - 6.4824
    - 0.3757
