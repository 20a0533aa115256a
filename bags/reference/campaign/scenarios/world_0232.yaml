# generated world standard-1-232 (rover_bringup.worlds)
scenario:
  name: standard-1-232
  seed: 1025307385
  start:
  - 2.0301
  - 2.1674
  - 1.704402
  goal:
  - -3.5014
  - 8.6458
  duration_s: 631.1
  rough_regions:
  - x_m: -0.4857
    y_m: 4.8997
    radius_m: 0.4345
    strength_c_c: 2.0119
    sharpness_l_c: 40.0
  - x_m: 1.0676
    y_m: 3.2471
    radius_m: 0.7976
    strength_c_c: 2.312
    sharpness_l_c: 40.0
  landmarks:
  - - -3.3787
    - 5.7613
  - - 0.7381
    - 0.148
  - - -2.6039
    - 4.8891
  - - -0.4494
    - 7.5704
  - - 2.1286
    - 5.6436
  - - -3.8844
    - 7.1693
  - - 1.0564
    - 4.8566
  - - -5.2521
    - 7.0485
  - - -2.7108
    - 4.1822
