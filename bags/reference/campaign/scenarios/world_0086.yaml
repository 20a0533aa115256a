# generated world standard-1-86 (rover_bringup.worlds)
scenario:
  name: standard-1-86
  seed: 1420385207
  start:
  - 5.5262
  - 2.6038
  - -2.606001
  goal:
  - -1.4941
  - 0.4667
  duration_s: 560.3
  rough_regions:
  - x_m: -0.1072
    y_m: 0.6995
    radius_m: 0.3088
    strength_c_c: 2.378
    sharpness_l_c: 40.0
  landmarks:
  - - -0.2379
    - 1.5239
  - - 5.2251
    - 5.1044
  - - 0.7646
    - -0.4481
  - - 3.903
    - 0.0473
  - - 0.815
    - 3.3339
  - - -0.8215
    - -1.5825
  - - 1.9932
    - 2.8165
