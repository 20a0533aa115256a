# generated world standard-1-42 (rover_bringup.worlds)
scenario:
  name: standard-1-42
  seed: 1897483546
  start:
  - 0.0099
  - 7.3179
  - -2.323096
  goal:
  - -7.6938
  - 3.1684
  duration_s: 645.0
  rough_regions:
  - x_m: -6.5431
    y_m: 4.0238
    radius_m: 0.7497
    strength_c_c: 2.007
    sharpness_l_c: 40.0
  - x_m: -2.2269
    y_m: 6.2327
    radius_m: 0.8055
    strength_c_c: 2.0056
    sharpness_l_c: 40.0
  landmarks:
  - - -5.657
    - 5.7651
  - - -4.9852
    - 2.6917
  - - -3.4251
    - 7.1809
  - - -0.4768
    - 7.7787
  - - -0.2709
    - 9.7274
