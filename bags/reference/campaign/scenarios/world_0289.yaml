# generated world hard-1-289 (rover_bringup.worlds)
scenario:
  name: hard-1-289
  seed: 1479486156
  start:
  - 4.856
  - 4.1681
  - -1.133536
  goal:
  - 10.5848
  - 5.4379
  duration_s: 472.1
  rough_regions:
  - x_m: 8.5873
    y_m: 5.1607
    radius_m: 0.3618
    strength_c_c: 2.2133
    sharpness_l_c: 40.0
  landmarks:
  - - 7.1294
    - 6.3766
  - - 8.6128
    - 2.872
  - - 6.4717
    - 6.0772
  - - 10.586
    - 4.1239
  - - 10.4464
    - 6.8159
  - - 3.9557
    - 4.9205
