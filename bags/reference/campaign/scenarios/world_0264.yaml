# generated world standard-1-264 (rover_bringup.worlds)
scenario:
  name: standard-1-264
  seed: 1657574620
  start:
  - 8.0077
  - 3.493
  - -1.135092
  goal:
  - 9.2863
  - -4.418
  duration_s: 600.8
  rough_regions:
  - x_m: 8.9384
    y_m: -3.4198
    radius_m: 0.3226
    strength_c_c: 1.2591
    sharpness_l_c: 40.0
  landmarks:
  - - 7.5912
    - 0.1149
  - - 6.6521
    - -1.6521
  - - 8.7571
    - 3.5058
  - - 6.5695
    - 3.1418
  - - 6.5744
    - -3.0483
  - - 7.0567
    - -0.8084
  - - 8.8127
    - 2.489
