# generated world standard-1-128 (rover_bringup.worlds)
scenario:
  name: standard-1-128
  seed: 1026907198
  start:
  - 6.7915
  - 8.6225
  - -0.274678
  goal:
  - 12.2565
  - 7.0825
  duration_s: 460.7
  rough_regions:
  - x_m: 11.0959
    y_m: 7.2866
    radius_m: 0.3076
    strength_c_c: 2.2286
    sharpness_l_c: 40.0
  - x_m: 8.2657
    y_m: 8.4715
    radius_m: 0.5739
    strength_c_c: 2.3107
    sharpness_l_c: 40.0
  landmarks:
  - - 13.5217
    - 7.9803
  - - 8.5008
    - 9.8429
  - - 6.1977
    - 7.4956
  - - 9.394
    - 5.8221
  - - 12.6448
    - 8.673
  - - 9.62
    - 5.7204
  - - 11.4158
    - 9.3634
  - - 11.4892
    - 8.2176
