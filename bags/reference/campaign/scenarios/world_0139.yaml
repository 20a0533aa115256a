# generated world hard-1-139 (rover_bringup.worlds)
scenario:
  name: hard-1-139
  seed: 1253010875
  start:
  - 1.4813
  - 4.9785
  - 0.035491
  goal:
  - 3.5301
  - 2.3361
  duration_s: 320.6
  rough_regions:
  - x_m: 2.7006
    y_m: 3.1169
    radius_m: 0.7286
    strength_c_c: 1.7731
    sharpness_l_c: 40.0
  landmarks:
  - - 1.3059
    - 3.6504
  - - 5.8081
    - 3.39
  - - 0.8728
    - 2.0417
  - - 4.9345
    - 3.0237
  - - 0.8797
    - 4.302
  - - 4.1775
    - 2.9865
  - - 2.1941
    - 2.7208
  - - 1.7128
    - 1.3246
