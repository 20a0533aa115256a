# generated world hard-1-55 (rover_bringup.worlds)
scenario:
  name: hard-1-55
  seed: 550450936
  start:
  - 5.5231
  - 4.4625
  - -1.629043
  goal:
  - 5.1524
  - -1.8961
  duration_s: 502.2
  rough_regions:
  - x_m: 5.1003
    y_m: -0.6652
    radius_m: 0.4588
    strength_c_c: 2.3671
    sharpness_l_c: 40.0
  - x_m: 5.2174
    y_m: 0.8147
    radius_m: 0.5004
    strength_c_c: 1.9662
    sharpness_l_c: 40.0
  landmarks:
  - - 7.1077
    - 1.8623
  - - 6.735
    - -0.2136
  - - 3.6289
    - -0.8992
  - - 4.5829
    - 3.6156
  - - 2.9047
    - 2.3072
  - - 6.2688
    - 3.2609
