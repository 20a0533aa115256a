# generated world hard-1-247 (rover_bringup.worlds)
scenario:
  name: hard-1-247
  seed: 1907730937
  start:
  - 6.9024
  - 4.3128
  - 2.273331
  goal:
  - 1.7152
  - 4.4265
  duration_s: 431.3
  rough_regions:
  - x_m: 2.748
    y_m: 4.5063
    radius_m: 0.6749
    strength_c_c: 2.0518
    sharpness_l_c: 40.0
  landmarks:
  - - 6.1293
    - 2.7527
  - - 6.1587
    - 3.7151
  - - 6.984
    - 3.0124
  - - 2.3717
    - 3.1963
  - - 5.1084
    - 6.7878
  - - 1.5357
    - 5.9732
  - - 1.632
    - 6.0121
  - - 4.388
    - 6.0474
  - - 3.2679
    - 3.1092
  - - 1.8645
    - 2.32
