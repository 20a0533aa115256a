# generated world hard-1-87 (rover_bringup.worlds)
scenario:
  name: hard-1-87
  seed: 484324072
  start:
  - 1.3044
  - 2.4942
  - -0.024026
  goal:
  - 2.5832
  - 6.2296
  duration_s: 356.9
  rough_regions:
  - x_m: 2.162
    y_m: 5.2463
    radius_m: 0.5836
    strength_c_c: 2.1372
    sharpness_l_c: 40.0
  landmarks:
  - - -0.8478
    - 3.7587
  - - 0.4198
    - 4.0652
  - - 3.412
    - 3.7585
  - - 3.12
    - 2.2713
  - - 1.9931
    - 2.1082
  - - 1.4987
    - 5.2402
  - - 0.478
    - 6.0734
  - - 4.0195
    - 4.8294
  - - 2.1781
    - 2.5783
  - - 3.1315
    - 3.9266
