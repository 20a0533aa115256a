# generated world hard-1-195 (rover_bringup.worlds)
scenario:
  name: hard-1-195
  seed: 1650687858
  start:
  - 0.574
  - 9.3197
  - -0.647154
  goal:
  - 1.478
  - 5.1707
  duration_s: 374.8
  rough_regions:
  - x_m: 0.8329
    y_m: 7.3472
    radius_m: 0.4024
    strength_c_c: 2.0961
    sharpness_l_c: 40.0
  landmarks:
  - - 2.8543
    - 10.381
  - - 3.4563
    - 5.0032
  - - -0.007
    - 4.7207
  - - 2.5654
    - 10.385
  - - 0.6133
    - 4.2896
  - - 2.4957
    - 8.1664
  - - 3.4193
    - 5.4171
  - - 3.3957
    - 5.0622
  - - -0.336
    - 8.8997
