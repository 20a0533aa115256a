# generated world standard-1-210 (rover_bringup.worlds)
scenario:
  name: standard-1-210
  seed: 1224892096
  start:
  - 7.8697
  - 8.8075
  - -0.771552
  goal:
  - 9.589
  - 3.0235
  duration_s: 482.0
  rough_regions:
  - x_m: 9.055
    y_m: 4.8572
    radius_m: 0.3597
    strength_c_c: 2.1326
    sharpness_l_c: 40.0
  landmarks:
  - - 11.7436
    - 3.7086
  - - 7.74
    - 1.7615
  - - 10.2199
    - 6.5445
  - - 9.3166
    - 9.4552
  - - 10.2338
    - 7.5421
  - - 9.9414
    - 7.7373
  - - 10.9068
    - 7.2338
  - - 11.3802
    - 4.0211
