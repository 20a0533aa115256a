# generated world standard-1-190 (rover_bringup.worlds)
scenario:
  name: standard-1-190
  seed: 480395878
  start:
  - 1.7593
  - 5.306
  - 1.81635
  goal:
  - 4.7283
  - 8.852
  duration_s: 397.5
  rough_regions:
  - x_m: 2.8359
    y_m: 6.0211
    radius_m: 0.8643
    strength_c_c: 2.1092
    sharpness_l_c: 40.0
  landmarks:
  - - 2.0079
    - 7.4149
  - - 3.5417
    - 3.6868
  - - 5.8394
    - 8.4249
  - - 0.3521
    - 5.7179
  - - 6.2608
    - 8.1268
  - - 3.9415
    - 8.8999
