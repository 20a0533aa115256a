# generated world standard-1-160 (rover_bringup.worlds)
scenario:
  name: standard-1-160
  seed: 81031670
  start:
  - 9.892
  - 5.1362
  - -2.854446
  goal:
  - 3.8231
  - 3.3439
  duration_s: 499.7
  rough_regions:
  - x_m: 7.0717
    y_m: 4.3169
    radius_m: 0.6927
    strength_c_c: 2.4881
    sharpness_l_c: 40.0
  landmarks:
  - - 11.2174
    - 3.8229
  - - 9.7912
    - 3.5732
  - - 2.8381
    - 5.1071
  - - 9.4656
    - 6.0624
  - - 6.7718
    - 6.4533
  - - 9.3605
    - 7.0336
