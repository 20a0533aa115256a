# generated world hard-1-133 (rover_bringup.worlds)
scenario:
  name: hard-1-133
  seed: 102930528
  start:
  - 8.585
  - 2.6208
  - -1.584362
  goal:
  - 15.9778
  - -0.9233
  duration_s: 611.9
  rough_regions:
  - x_m: 14.1404
    y_m: -0.1619
    radius_m: 0.585
    strength_c_c: 1.3575
    sharpness_l_c: 40.0
  - x_m: 10.1751
    y_m: 2.0417
    radius_m: 0.3122
    strength_c_c: 2.4071
    sharpness_l_c: 40.0
  landmarks:
  - - 8.8444
    - 0.3252
  - - 13.2671
    - 2.9313
  - - 9.786
    - 0.5656
  - - 11.6214
    - -0.9349
  - - 13.7648
    - -2.4555
  - - 12.188
    - 1.8012
  - - 9.9415
    - 3.4193
  - - 11.4293
    - 2.4204
  - - 8.0639
    - 1.9365
