# generated world hard-1-23 (rover_bringup.worlds)
scenario:
  name: hard-1-23
  seed: 1774477638
  start:
  - 7.3206
  - 5.3003
  - -3.024826
  goal:
  - -0.9486
  - 4.3304
  duration_s: 619.6
  rough_regions:
  - x_m: 6.1048
    y_m: 4.866
    radius_m: 0.972
    strength_c_c: 2.0138
    sharpness_l_c: 40.0
  - x_m: 3.6169
    y_m: 4.81
    radius_m: 0.342
    strength_c_c: 2.0001
    sharpness_l_c: 40.0
  - x_m: 1.6655
    y_m: 4.8254
    radius_m: 0.5546
    strength_c_c: 1.3937
    sharpness_l_c: 40.0
  landmarks:
  - - 3.1123
    - 5.9403
  - - 4.4529
    - 6.1849
  - - 4.5711
    - 3.1437
  - - 5.9452
    - 3.282
  - - 3.5956
    - 5.7892
  - - 4.3283
    - 7.1746
