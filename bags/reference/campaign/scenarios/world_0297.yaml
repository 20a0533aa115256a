# generated world hard-1-297 (rover_bringup.worlds)
scenario:
  name: hard-1-297
  seed: 147632994
  start:
  - 2.4471
  - 6.6658
  - -2.9453
  goal:
  - -1.7428
  - 1.4077
  duration_s: 523.4
  rough_regions:
  - x_m: 0.5484
    y_m: 4.093
    radius_m: 0.3449
    strength_c_c: 1.361
    sharpness_l_c: 40.0
  - x_m: 1.9014
    y_m: 5.5192
    radius_m: 0.8024
    strength_c_c: 1.8634
    sharpness_l_c: 40.0
  - x_m: -1.0747
    y_m: 2.8184
    radius_m: 0.7356
    strength_c_c: 1.2955
    sharpness_l_c: 40.0
  landmarks:
  - - -0.1903
    - 6.2737
  - - -1.8912
    - 3.0253
  - - 0.1203
    - 1.1894
