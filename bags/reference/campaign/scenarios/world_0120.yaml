# generated world standard-1-120 (rover_bringup.worlds)
scenario:
  name: standard-1-120
  seed: 665572000
  start:
  - 6.2319
  - 3.2895
  - -2.580819
  goal:
  - -0.541
  - 3.0087
  duration_s: 526.7
  rough_regions:
  - x_m: 3.1856
    y_m: 3.2437
    radius_m: 0.5495
    strength_c_c: 2.3768
    sharpness_l_c: 40.0
  landmarks:
  - - 5.3244
    - 5.3849
  - - -0.5812
    - 4.1278
  - - 0.3309
    - 1.3975
  - - 0.849
    - 3.7822
  - - 5.3859
    - 0.8603
  - - 5.0526
    - 2.2509
