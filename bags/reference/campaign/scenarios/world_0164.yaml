# generated world standard-1-164 (rover_bringup.worlds)
scenario:
  name: standard-1-164
  seed: 1168858480
  start:
  - 5.3208
  - 0.308
  - -0.327245
  goal:
  - 13.0249
  - -2.3072
  duration_s: 608.1
  rough_regions:
  - x_m: 7.0629
    y_m: -0.5277
    radius_m: 0.4724
    strength_c_c: 1.5126
    sharpness_l_c: 40.0
  landmarks:
  - - 10.9603
    - -0.4745
  - - 14.1248
    - -0.4677
  - - 10.8375
    - -0.4188
  - - 13.2262
    - -1.1909
  - - 12.1326
    - -1.1743
