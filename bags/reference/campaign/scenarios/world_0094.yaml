# generated world standard-1-94 (rover_bringup.worlds)
scenario:
  name: standard-1-94
  seed: 1976751066
  start:
  - 3.4808
  - 3.6024
  - 0.887584
  goal:
  - 8.6807
  - 0.3478
  duration_s: 488.1
  rough_regions:
  - x_m: 6.0106
    y_m: 1.844
    radius_m: 0.8426
    strength_c_c: 1.2931
    sharpness_l_c: 40.0
  landmarks:
  - - 6.012
    - -0.5468
  - - 2.4846
    - 1.6296
  - - 7.7964
    - 3.3308
  - - 4.8484
    - 4.52
  - - 2.564
    - 3.0622
  - - 7.2359
    - 4.1142
  - - 7.5233
    - 2.3103
  - - 3.9516
    - 4.9648
