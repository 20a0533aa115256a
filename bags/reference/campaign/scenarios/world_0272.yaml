# generated world standard-1-272 (rover_bringup.worlds)
scenario:
  name: standard-1-272
  seed: 525943237
  start:
  - 6.3339
  - 2.5291
  - 2.521671
  goal:
  - 5.367
  - 10.63
  duration_s: 609.5
  rough_regions:
  - x_m: 5.9586
    y_m: 8.8808
    radius_m: 0.7693
    strength_c_c: 1.9028
    sharpness_l_c: 40.0
  - x_m: 5.9289
    y_m: 3.8404
    radius_m: 0.4132
    strength_c_c: 1.3965
    sharpness_l_c: 40.0
  landmarks:
  - - 4.4183
    - 8.5866
  - - 7.2797
    - 3.1992
  - - 7.0726
    - 5.0073
  - - 3.3508
    - 10.0301
  - - 3.1733
    - 9.0532
  - - 7.1736
    - 1.9389
  - - 4.0004
    - 7.8335
