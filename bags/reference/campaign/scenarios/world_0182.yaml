# generated world standard-1-182 (rover_bringup.worlds)
scenario:
  name: standard-1-182
  seed: 1407591378
  start:
  - 8.1796
  - 4.8611
  - -1.657168
  goal:
  - 3.6301
  - 4.9228
  duration_s: 393.0
  rough_regions:
  - x_m: 6.9281
    y_m: 5.0623
    radius_m: 0.8419
    strength_c_c: 1.9304
    sharpness_l_c: 40.0
  - x_m: 5.3438
    y_m: 4.9824
    radius_m: 0.4361
    strength_c_c: 2.0378
    sharpness_l_c: 40.0
  landmarks:
  - - 6.9198
    - 3.5678
  - - 8.4279
    - 4.1842
  - - 2.9756
    - 2.885
  - - 7.1171
    - 3.839
