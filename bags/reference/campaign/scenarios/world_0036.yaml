# generated world standard-1-36 (rover_bringup.worlds)
scenario:
  name: standard-1-36
  seed: 623763453
  start:
  - 4.1739
  - 2.0467
  - -3.061768
  goal:
  - -1.0033
  - 6.9848
  duration_s: 549.3
  rough_regions:
  - x_m: -0.1123
    y_m: 5.7442
    radius_m: 0.6363
    strength_c_c: 1.3956
    sharpness_l_c: 40.0
  landmarks:
  - - 4.0212
    - 5.0544
  - - 5.049
    - 3.7884
  - - 3.2032
    - 0.3494
  - - 3.8812
    - 5.1348
  - - 3.1262
    - -0.0218
