# generated world hard-1-243 (rover_bringup.worlds)
scenario:
  name: hard-1-243
  seed: 1473635482
  start:
  - 6.117
  - 0.1731
  - 2.044065
  goal:
  - 3.0539
  - 4.4696
  duration_s: 436.6
  rough_regions:
  - x_m: 3.8217
    y_m: 3.3756
    radius_m: 0.3248
    strength_c_c: 1.7105
    sharpness_l_c: 40.0
  - x_m: 5.1933
    y_m: 1.3595
    radius_m: 0.4677
    strength_c_c: 2.0128
    sharpness_l_c: 40.0
  landmarks:
  - - 3.7852
    - 1.5142
  - - 5.4505
    - 2.9221
  - - 6.7706
    - 1.1704
  - - 6.5441
    - 2.3747
  - - 3.1823
    - 1.8174
