# generated world standard-1-254 (rover_bringup.worlds)
scenario:
  name: standard-1-254
  seed: 96733924
  start:
  - 6.7345
  - 9.7403
  - 0.29074
  goal:
  - 12.8762
  - 11.578
  duration_s: 504.6
  rough_regions:
  - x_m: 11.6256
    y_m: 11.1837
    radius_m: 0.6486
    strength_c_c: 1.4525
    sharpness_l_c: 40.0
  - x_m: 8.6844
    y_m: 9.8847
    radius_m: 0.7358
    strength_c_c: 2.0653
    sharpness_l_c: 40.0
  landmarks:
  - - 8.2834
    - 12.2594
  - - 9.118
    - 9.7473
  - - 11.8427
    - 13.1172
  - - 7.7338
    - 7.493
  - - 11.1723
    - 9.5663
  - - 10.363
    - 13.2001
  - - 11.6415
    - 12.4474
