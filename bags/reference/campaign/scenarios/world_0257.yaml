# generated world hard-1-257 (rover_bringup.worlds)
scenario:
  name: hard-1-257
  seed: 1563281506
  start:
  - 2.1003
  - 9.7768
  - -1.440645
  goal:
  - 0.4426
  - 1.2966
  duration_s: 638.4
  rough_regions:
  - x_m: 0.5733
    y_m: 2.3267
    radius_m: 0.4918
    strength_c_c: 2.2349
    sharpness_l_c: 40.0
  landmarks:
  - - 2.9841
    - 6.2752
  - - -0.2537
    - 2.8401
  - - 0.2731
    - 8.7429
  - - -0.9263
    - 3.9248
  - - 1.1438
    - 0.8911
  - - 0.0332
    - 8.8456
  - - 3.2869
    - 10.3245
  - - 1.5024
    - 3.0982
  - - -0.1131
    - 10.0886
  - - 3.5294
    - 6.9831
  - - 2.9053
    - 6.9256
