# generated world standard-1-274 (rover_bringup.worlds)
scenario:
  name: standard-1-274
  seed: 118089818
  start:
  - 6.2418
  - 5.9244
  - 0.414435
  goal:
  - 10.1888
  - 12.4311
  duration_s: 576.6
  rough_regions:
  - x_m: 7.2093
    y_m: 7.5943
    radius_m: 0.3329
    strength_c_c: 2.2205
    sharpness_l_c: 40.0
  landmarks:
  - - 8.3515
    - 5.6951
  - - 6.6643
    - 11.3636
  - - 10.2543
    - 11.2365
  - - 7.764
    - 13.184
