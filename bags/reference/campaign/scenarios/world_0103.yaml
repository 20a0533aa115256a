# generated world hard-1-103 (rover_bringup.worlds)
scenario:
  name: hard-1-103
  seed: 1792578840
  start:
  - 8.7767
  - 1.94
  - -0.048494
  goal:
  - 11.8091
  - 7.5491
  duration_s: 502.6
  rough_regions:
  - x_m: 10.8021
    y_m: 4.6466
    radius_m: 0.9421
    strength_c_c: 2.1268
    sharpness_l_c: 40.0
  landmarks:
  - - 12.3172
    - 3.6995
  - - 8.3727
    - 4.8511
  - - 10.0572
    - 7.0115
  - - 11.041
    - 9.0141
  - - 9.0836
    - 4.627
  - - 8.0359
    - 1.9423
  - - 11.6085
    - 4.2348
  - - 7.7157
    - 4.0423
