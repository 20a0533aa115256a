# generated world hard-1-127 (rover_bringup.worlds)
scenario:
  name: hard-1-127
  seed: 1183976303
  start:
  - 4.7523
  - 2.3213
  - -3.037459
  goal:
  - 0.1153
  - -4.7292
  duration_s: 626.3
  rough_regions:
  - x_m: 3.4805
    y_m: 0.4276
    radius_m: 0.4033
    strength_c_c: 1.3237
    sharpness_l_c: 40.0
  - x_m: 1.9889
    y_m: -1.2678
    radius_m: 0.7125
    strength_c_c: 2.374
    sharpness_l_c: 40.0
  landmarks:
  - - 0.9802
    - -0.794
  - - -0.9726
    - -2.8655
  - - 1.5546
    - -6.3795
  - - -0.959
    - -3.3219
  - - -0.1004
    - -3.6219
  - - 2.0771
    - -3.5835
  - - 0.9647
    - 0.3131
  - - 3.0214
    - 4.0268
  - - 4.5625
    - -0.4249
