# generated world standard-1-206 (rover_bringup.worlds)
scenario:
  name: standard-1-206
  seed: 1927679731
  start:
  - 6.4298
  - 0.0726
  - 0.286363
  goal:
  - 11.6572
  - 1.6119
  duration_s: 447.0
  rough_regions:
  - x_m: 7.9891
    y_m: 0.288
    radius_m: 0.6439
    strength_c_c: 2.1993
    sharpness_l_c: 40.0
  - x_m: 10.0263
    y_m: 1.1974
    radius_m: 0.6514
    strength_c_c: 1.4684
    sharpness_l_c: 40.0
  landmarks:
  - - 6.5423
    - 1.864
  - - 9.7199
    - 0.1892
  - - 10.2885
    - -0.6593
  - - 7.6548
    - -0.9751
  - - 8.6033
    - -1.5539
  - - 11.7636
    - -0.149
  - - 7.424
    - 2.2541
