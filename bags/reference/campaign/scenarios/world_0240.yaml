# generated world standard-1-240 (rover_bringup.worlds)
scenario:
  name: standard-1-240
  seed: 920533749
  start:
  - 0.4424
  - 2.5308
  - -1.264977
  goal:
  - -1.0294
  - -2.1534
  duration_s: 414.6
  rough_regions:
  - x_m: 0.2635
    y_m: 0.9832
    radius_m: 0.5584
    strength_c_c: 1.2813
    sharpness_l_c: 40.0
  - x_m: -0.8036
    y_m: -0.8732
    radius_m: 0.3452
    strength_c_c: 1.7526
    sharpness_l_c: 40.0
  landmarks:
  - - -1.8627
    - 1.3073
  - - -1.7231
    - 0.6531
  - - 0.6957
    - -3.3343
  - - -2.5524
    - 1.1018
  - - -2.0298
    - 2.1588
  - - 0.9806
    - -0.8628
  - - -1.6832
    - 0.8263
  - - 1.5206
    - -1.1339
  - - 0.9326
    - 0.847
