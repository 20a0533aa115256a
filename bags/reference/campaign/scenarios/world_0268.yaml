# generated world standard-1-268 (rover_bringup.worlds)
scenario:
  name: standard-1-268
  seed: 595445170
  start:
  - 2.0462
  - 2.0924
  - 2.941332
  goal:
  - -1.4067
  - -2.2831
  duration_s: 454.4
  rough_regions:
  - x_m: 0.0409
    y_m: -1.0124
    radius_m: 0.6001
    strength_c_c: 1.8244
    sharpness_l_c: 40.0
  landmarks:
  - - -0.0792
    - 3.1824
  - - -1.7054
    - -0.6558
  - - 0.2687
    - 2.4836
  - - 3.1314
    - -0.2291
  - - 3.2357
    - 0.0796
