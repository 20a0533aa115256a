# generated world standard-1-250 (rover_bringup.worlds)
scenario:
  name: standard-1-250
  seed: 868614950
  start:
  - 7.8375
  - 4.7564
  - -1.619975
  goal:
  - 9.8433
  - 0.2207
  duration_s: 417.6
  rough_regions:
  - x_m: 9.3102
    y_m: 1.7201
    radius_m: 0.8424
    strength_c_c: 1.6001
    sharpness_l_c: 40.0
  landmarks:
  - - 8.1291
    - -0.1286
  - - 10.0404
    - 4.3006
  - - 10.6872
    - 3.2119
  - - 10.4787
    - 2.9277
  - - 8.7413
    - 6.0209
