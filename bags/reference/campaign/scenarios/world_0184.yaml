# generated world standard-1-184 (rover_bringup.worlds)
scenario:
  name: standard-1-184
  seed: 1414831417
  start:
  - 9.6442
  - 6.5648
  - -0.300126
  goal:
  - 14.8042
  - 12.0333
  duration_s: 571.1
  rough_regions:
  - x_m: 11.5898
    y_m: 8.461
    radius_m: 0.587
    strength_c_c: 1.9187
    sharpness_l_c: 40.0
  - x_m: 12.884
    y_m: 9.845
    radius_m: 0.6362
    strength_c_c: 2.4216
    sharpness_l_c: 40.0
  landmarks:
  - - 13.9803
    - 12.1074
  - - 14.0002
    - 9.0903
  - - 11.9682
    - 6.3678
  - - 12.0297
    - 11.7652
  - - 7.926
    - 7.5285
  - - 11.6563
    - 7.7285
  - - 12.74
    - 10.978
  - - 12.7139
    - 6.9617
