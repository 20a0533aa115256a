# generated world hard-1-235 (rover_bringup.worlds)
scenario:
  name: hard-1-235
  seed: 320805051
  start:
  - 8.136
  - 9.4985
  - -1.536754
  goal:
  - 7.509
  - 4.1813
  duration_s: 441.2
  rough_regions:
  - x_m: 7.725
    y_m: 6.4282
    radius_m: 0.3216
    strength_c_c: 2.0874
    sharpness_l_c: 40.0
  landmarks:
  - - 7.4244
    - 10.1577
  - - 10.1569
    - 6.1396
  - - 5.478
    - 6.9761
  - - 5.9036
    - 6.0743
  - - 5.911
    - 7.3234
