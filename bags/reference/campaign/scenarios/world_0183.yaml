# generated world hard-1-183 (rover_bringup.worlds)
scenario:
  name: hard-1-183
  seed: 1262868819
  start:
  - 7.8363
  - 9.756
  - -0.879121
  goal:
  - 13.6534
  - 5.2983
  duration_s: 559.7
  rough_regions:
  - x_m: 12.5024
    y_m: 5.7629
    radius_m: 0.7783
    strength_c_c: 2.1821
    sharpness_l_c: 40.0
  landmarks:
  - - 12.5012
    - 7.3251
  - - 10.7469
    - 4.7334
  - - 6.6763
    - 8.1535
  - - 10.5787
    - 6.3131
  - - 14.6116
    - 5.3422
  - - 12.3782
    - 8.4331
  - - 8.5436
    - 8.3045
  - - 9.548
    - 7.1973
  - - 8.007
    - 7.2772
  - - 13.087
    - 8.4481
