# generated world hard-1-71 (rover_bringup.worlds)
scenario:
  name: hard-1-71
  seed: 1292292869
  start:
  - 3.7317
  - 3.6916
  - -2.084788
  goal:
  - -0.9044
  - -0.8482
  duration_s: 509.3
  rough_regions:
  - x_m: 1.0938
    y_m: 1.456
    radius_m: 0.5858
    strength_c_c: 1.3803
    sharpness_l_c: 40.0
  - x_m: 0.313
    y_m: 0.4769
    radius_m: 0.3618
    strength_c_c: 2.4035
    sharpness_l_c: 40.0
  landmarks:
  - - 3.1575
    - 4.8252
  - - -0.6683
    - 0.5948
  - - 0.5387
    - 2.1236
  - - 5.4241
    - 1.9558
  - - -0.7377
    - 1.0123
  - - -1.049
    - 1.2629
  - - -2.6205
    - -0.0038
