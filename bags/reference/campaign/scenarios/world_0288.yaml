# generated world standard-1-288 (rover_bringup.worlds)
scenario:
  name: standard-1-288
  seed: 1391128351
  start:
  - 0.1595
  - 6.3194
  - -0.890306
  goal:
  - 4.1668
  - 4.1942
  duration_s: 392.2
  rough_regions:
  - x_m: 2.1642
    y_m: 5.1066
    radius_m: 0.3754
    strength_c_c: 1.4126
    sharpness_l_c: 40.0
  landmarks:
  - - 1.1093
    - 8.2864
  - - 1.6542
    - 4.509
  - - 2.4132
    - 3.8436
  - - -0.3415
    - 4.2453
  - - 5.8944
    - 5.5251
