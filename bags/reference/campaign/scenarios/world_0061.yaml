# generated world hard-1-61 (rover_bringup.worlds)
scenario:
  name: hard-1-61
  seed: 2073712623
  start:
  - 3.3529
  - 7.1459
  - -0.330134
  goal:
  - 5.7287
  - 10.1835
  duration_s: 351.4
  rough_regions:
  - x_m: 5.0688
    y_m: 8.9447
    radius_m: 0.5578
    strength_c_c: 1.996
    sharpness_l_c: 40.0
  landmarks:
  - - 3.7431
    - 6.3398
  - - 2.466
    - 7.9793
  - - 5.5881
    - 11.2477
