# generated world standard-1-4 (rover_bringup.worlds)
scenario:
  name: standard-1-4
  seed: 1447894517
  start:
  - 8.5028
  - 9.2236
  - -0.662334
  goal:
  - 14.7276
  - 10.0294
  duration_s: 496.6
  rough_regions:
  - x_m: 11.7657
    y_m: 9.4158
    radius_m: 0.3804
    strength_c_c: 1.4765
    sharpness_l_c: 40.0
  landmarks:
  - - 8.2437
    - 10.6528
  - - 14.5214
    - 8.442
  - - 10.3343
    - 7.9961
  - - 11.8756
    - 7.8284
  - - 15.8253
    - 8.6348
  - - 8.7123
    - 7.0029
  - - 14.0494
    - 10.9186
  - - 9.237
    - 6.8446
