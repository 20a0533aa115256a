# generated world standard-1-82 (rover_bringup.worlds)
scenario:
  name: standard-1-82
  seed: 163979149
  start:
  - 0.6334
  - 0.2691
  - -1.47691
  goal:
  - 4.6667
  - -2.601
  duration_s: 417.0
  rough_regions:
  - x_m: 3.8721
    y_m: -1.8813
    radius_m: 0.7162
    strength_c_c: 1.3276
    sharpness_l_c: 40.0
  landmarks:
  - - 2.6949
    - 0.373
  - - 4.8667
    - -1.2942
  - - 3.9318
    - -3.6437
  - - 6.238
    - -1.91
  - - 4.6423
    - -0.7154
  - - 4.8684
    - -1.4673
  - - 3.7721
    - -0.6893
  - - 1.6575
    - 1.0888
