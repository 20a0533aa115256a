# generated world standard-1-204 (rover_bringup.worlds)
scenario:
  name: standard-1-204
  seed: 918514020
  start:
  - 2.6093
  - 1.0548
  - -2.167461
  goal:
  - -4.5484
  - 0.0338
  duration_s: 553.8
  rough_regions:
  - x_m: -3.1434
    y_m: 0.2095
    radius_m: 0.6062
    strength_c_c: 2.378
    sharpness_l_c: 40.0
  landmarks:
  - - 3.9295
    - -1.2314
  - - -3.6732
    - 1.7779
  - - -2.6159
    - -1.4006
  - - -1.7875
    - -0.6294
  - - 0.0734
    - -0.9394
  - - -3.8099
    - 1.7104
