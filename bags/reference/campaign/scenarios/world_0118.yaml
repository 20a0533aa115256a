# generated world standard-1-118 (rover_bringup.worlds)
scenario:
  name: standard-1-118
  seed: 2061642415
  start:
  - 7.9663
  - 0.7543
  - 1.429057
  goal:
  - 15.1304
  - 0.7634
  duration_s: 549.8
  rough_regions:
  - x_m: 13.974
    y_m: 0.425
    radius_m: 0.6558
    strength_c_c: 1.628
    sharpness_l_c: 40.0
  - x_m: 11.9622
    y_m: 1.0382
    radius_m: 0.585
    strength_c_c: 2.3101
    sharpness_l_c: 40.0
  landmarks:
  - - 15.2078
    - -0.4806
  - - 10.8884
    - -1.4582
  - - 6.98
    - -0.5534
