# generated world hard-1-117 (rover_bringup.worlds)
scenario:
  name: hard-1-117
  seed: 634513980
  start:
  - 8.9093
  - 9.8275
  - 1.907348
  goal:
  - 9.3302
  - 17.7734
  duration_s: 597.4
  rough_regions:
  - x_m: 8.6887
    y_m: 12.308
    radius_m: 0.7685
    strength_c_c: 2.2745
    sharpness_l_c: 40.0
  - x_m: 9.1156
    y_m: 15.6276
    radius_m: 0.712
    strength_c_c: 1.7479
    sharpness_l_c: 40.0
  landmarks:
  - - 7.1879
    - 12.0423
  - - 11.2206
    - 13.5293
  - - 7.9155
    - 12.8014
  - - 6.891
    - 18.7063
  - - 11.5266
    - 15.7399
