# generated world standard-1-112 (rover_bringup.worlds)
scenario:
  name: standard-1-112
  seed: 43227020
  start:
  - 3.8397
  - 1.1048
  - 0.94152
  goal:
  - 9.6342
  - -1.9471
  duration_s: 512.9
  rough_regions:
  - x_m: 8.4956
    y_m: -1.5623
    radius_m: 0.7736
    strength_c_c: 1.2047
    sharpness_l_c: 40.0
  - x_m: 5.1828
    y_m: 0.6006
    radius_m: 0.3265
    strength_c_c: 1.4677
    sharpness_l_c: 40.0
  landmarks:
  - - 7.5558
    - -3.1727
  - - 4.6579
    - 1.3631
  - - 7.418
    - -2.436
