# generated world standard-1-186 (rover_bringup.worlds)
scenario:
  name: standard-1-186
  seed: 1889706587
  start:
  - 0.6235
  - 4.3113
  - 2.120922
  goal:
  - 0.523
  - 9.7566
  duration_s: 446.8
  rough_regions:
  - x_m: 0.614
    y_m: 8.1588
    radius_m: 0.4064
    strength_c_c: 1.8364
    sharpness_l_c: 40.0
  landmarks:
  - - -0.8218
    - 6.9002
  - - 2.5043
    - 9.9812
  - - -0.1806
    - 5.7977
