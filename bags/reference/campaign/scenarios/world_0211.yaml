# generated world hard-1-211 (rover_bringup.worlds)
scenario:
  name: hard-1-211
  seed: 269622278
  start:
  - 6.204
  - 6.156
  - 2.586876
  goal:
  - -0.4566
  - 4.3915
  duration_s: 533.4
  rough_regions:
  - x_m: 4.2913
    y_m: 5.6028
    radius_m: 0.6435
    strength_c_c: 1.2399
    sharpness_l_c: 40.0
  - x_m: 1.299
    y_m: 4.6482
    radius_m: 0.4468
    strength_c_c: 2.3667
    sharpness_l_c: 40.0
  landmarks:
  - - 1.5847
    - 2.7815
  - - 0.3062
    - 5.8705
  - - 2.3432
    - 7.4558
  - - 1.0046
    - 3.2045
  - - 6.5949
    - 8.2029
  - - 4.088
    - 3.4336
  - - 4.2507
    - 8.0869
  - - 5.8249
    - 4.1088
