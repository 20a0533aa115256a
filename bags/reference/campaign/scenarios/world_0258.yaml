# generated world standard-1-258 (rover_bringup.worlds)
scenario:
  name: standard-1-258
  seed: 924663201
  start:
  - 6.392
  - 3.0036
  - 2.980234
  goal:
  - 0.5658
  - -0.8744
  duration_s: 539.9
  rough_regions:
  - x_m: 1.5715
    y_m: -0.1756
    radius_m: 0.3741
    strength_c_c: 2.3166
    sharpness_l_c: 40.0
  landmarks:
  - - 7.3297
    - 1.0384
  - - 4.1447
    - 3.7369
  - - 2.4357
    - -0.8922
