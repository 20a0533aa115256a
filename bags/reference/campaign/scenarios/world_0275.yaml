# generated world hard-1-275 (rover_bringup.worlds)
scenario:
  name: hard-1-275
  seed: 1712961814
  start:
  - 9.5273
  - 1.3864
  - -0.881079
  goal:
  - 14.7476
  - -4.9423
  duration_s: 612.2
  rough_regions:
  - x_m: 13.7464
    y_m: -4.0183
    radius_m: 0.8328
    strength_c_c: 2.2561
    sharpness_l_c: 40.0
  landmarks:
  - - 15.3663
    - -2.5789
  - - 12.7148
    - -0.6588
  - - 12.3207
    - -0.7458
  - - 12.4107
    - -4.0851
  - - 7.3704
    - 0.5934
  - - 11.3551
    - -4.6062
  - - 11.1962
    - 1.0621
  - - 11.6463
    - -3.6437
  - - 13.5251
    - -7.0325
  - - 11.5062
    - -4.5282
