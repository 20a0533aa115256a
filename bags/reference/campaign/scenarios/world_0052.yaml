# generated world standard-1-52 (rover_bringup.worlds)
scenario:
  name: standard-1-52
  seed: 1889225286
  start:
  - 9.82
  - 0.6666
  - -0.310933
  goal:
  - 13.2992
  - 6.5674
  duration_s: 531.0
  rough_regions:
  - x_m: 10.9401
    y_m: 1.7952
    radius_m: 0.7363
    strength_c_c: 1.3546
    sharpness_l_c: 40.0
  landmarks:
  - - 15.4295
    - 6.0974
  - - 11.8116
    - 6.9833
  - - 11.241
    - 0.091
