# generated world standard-1-138 (rover_bringup.worlds)
scenario:
  name: standard-1-138
  seed: 516809553
  start:
  - 0.7776
  - 3.2596
  - -3.112543
  goal:
  - -1.2269
  - -2.189
  duration_s: 468.3
  rough_regions:
  - x_m: -0.2919
    y_m: -1.1752
    radius_m: 0.896
    strength_c_c: 2.0225
    sharpness_l_c: 40.0
  landmarks:
  - - -1.6592
    - 3.0096
  - - 1.3766
    - -1.4084
  - - -0.3125
    - 4.3144
  - - -0.1733
    - 4.3181
  - - -0.1637
    - 4.1693
  - - -0.5002
    - 2.7987
  - - 2.732
    - 2.5394
