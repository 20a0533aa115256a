# generated world standard-1-292 (rover_bringup.worlds)
scenario:
  name: standard-1-292
  seed: 1752428591
  start:
  - 1.5295
  - 4.6271
  - -1.336796
  goal:
  - 8.8299
  - 0.178
  duration_s: 633.0
  rough_regions:
  - x_m: 7.9037
    y_m: 0.8652
    radius_m: 0.383
    strength_c_c: 1.6218
    sharpness_l_c: 40.0
  - x_m: 5.1271
    y_m: 2.0643
    radius_m: 0.7993
    strength_c_c: 1.3337
    sharpness_l_c: 40.0
  landmarks:
  - - 5.0029
    - 1.7635
  - - 3.5823
    - 6.2043
  - - 4.7946
    - 3.521
  - - 5.5683
    - 0.3552
  - - 7.591
    - -1.0047
  - - 6.4455
    - -0.0381
  - - 1.7852
    - 5.7174
  - - 3.3618
    - 1.226
  - - 6.9059
    - -1.0828
