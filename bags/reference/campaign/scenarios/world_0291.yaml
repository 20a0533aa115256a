# generated world hard-1-291 (rover_bringup.worlds)
scenario:
  name: hard-1-291
  seed: 2023480833
  start:
  - 1.8279
  - 5.9514
  - -0.373111
  goal:
  - 5.0922
  - 4.6736
  duration_s: 330.3
  rough_regions:
  - x_m: 4.0535
    y_m: 4.8511
    radius_m: 0.731
    strength_c_c: 2.1344
    sharpness_l_c: 40.0
  landmarks:
  - - 4.793
    - 5.8818
  - - 0.4158
    - 4.44
  - - 1.6443
    - 4.4453
  - - 6.476
    - 5.5475
  - - 2.2499
    - 3.4471
  - - 5.0447
    - 6.2415
  - - 3.2144
    - 7.0387
  - - 2.1209
    - 6.5986
  - - 1.078
    - 4.1513
  - - 6.1213
    - 6.7518
