# generated world hard-1-161 (rover_bringup.worlds)
scenario:
  name: hard-1-161
  seed: 518977657
  start:
  - 4.5651
  - 8.39
  - -1.767034
  goal:
  - 8.4857
  - 4.4152
  duration_s: 455.0
  rough_regions:
  - x_m: 7.2492
    y_m: 5.2969
    radius_m: 0.857
    strength_c_c: 2.2721
    sharpness_l_c: 40.0
  - x_m: 5.6579
    y_m: 7.008
    radius_m: 0.7385
    strength_c_c: 2.4602
    sharpness_l_c: 40.0
  landmarks:
  - - 4.9714
    - 5.1524
  - - 7.8651
    - 4.1783
  - - 5.9595
    - 5.4722
  - - 6.5279
    - 5.168
  - - 8.2236
    - 5.9991
  - - 6.3255
    - 9.3248
  - - 5.4868
    - 6.5857
