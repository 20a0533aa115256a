# generated world standard-1-286 (rover_bringup.worlds)
scenario:
  name: standard-1-286
  seed: 1520299829
  start:
  - 4.6282
  - 0.4609
  - -0.129059
  goal:
  - 8.7172
  - 4.3809
  duration_s: 459.9
  rough_regions:
  - x_m: 5.6353
    y_m: 1.4271
    radius_m: 0.8839
    strength_c_c: 2.3833
    sharpness_l_c: 40.0
  landmarks:
  - - 2.7408
    - 1.1578
  - - 5.854
    - -0.6247
  - - 10.4706
    - 3.2104
  - - 10.1493
    - 3.5085
