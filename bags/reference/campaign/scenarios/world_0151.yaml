# generated world hard-1-151 (rover_bringup.worlds)
scenario:
  name: hard-1-151
  seed: 13110288
  start:
  - 1.3228
  - 2.9167
  - 2.126044
  goal:
  - -0.2766
  - 9.9536
  duration_s: 553.0
  rough_regions:
  - x_m: 0.2031
    y_m: 8.9765
    radius_m: 0.459
    strength_c_c: 2.2447
    sharpness_l_c: 40.0
  - x_m: 0.6427
    y_m: 5.6323
    radius_m: 0.8188
    strength_c_c: 1.9185
    sharpness_l_c: 40.0
  landmarks:
  - - 3.0389
    - 4.9185
  - - 2.739
    - 7.7699
  - - 2.4099
    - 3.8035
  - - -1.942
    - 9.0757
  - - -1.515
    - 8.803
  - - 1.8473
    - 5.7737
  - - -0.3248
    - 3.7648
  - - 1.8413
    - 4.6044
  - - -0.5025
    - 6.0715
  - - -2.0589
    - 8.5225
  - - 1.5822
    - 8.6428
