# generated world hard-1-131 (rover_bringup.worlds)
scenario:
  name: hard-1-131
  seed: 1441555439
  start:
  - 7.3294
  - 5.7037
  - 1.813621
  goal:
  - 5.9388
  - 11.3177
  duration_s: 467.0
  rough_regions:
  - x_m: 6.6308
    y_m: 9.3291
    radius_m: 0.6778
    strength_c_c: 2.1264
    sharpness_l_c: 40.0
  landmarks:
  - - 7.5239
    - 7.62
  - - 7.941
    - 8.7012
  - - 8.8595
    - 5.6334
  - - 7.673
    - 7.7853
  - - 8.1376
    - 7.2457
  - - 7.7997
    - 12.254
  - - 8.7672
    - 5.9468
  - - 6.0427
    - 7.6447
  - - 6.1966
    - 7.104
  - - 5.2675
    - 4.3683
  - - 4.7982
    - 9.6944
