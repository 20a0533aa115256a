# generated world standard-1-16 (rover_bringup.worlds)
scenario:
  name: standard-1-16
  seed: 645037811
  start:
  - 3.4484
  - 0.5514
  - -2.546748
  goal:
  - -2.4671
  - 0.7283
  duration_s: 475.1
  rough_regions:
  - x_m: 0.0806
    y_m: 0.672
    radius_m: 0.4608
    strength_c_c: 2.461
    sharpness_l_c: 40.0
  - x_m: 2.2143
    y_m: 0.8186
    radius_m: 0.5523
    strength_c_c: 1.3833
    sharpness_l_c: 40.0
  landmarks:
  - - -2.7207
    - 1.8736
  - - 0.6631
    - 1.6796
  - - 3.9243
    - -1.1015
  - - -3.3444
    - 2.9055
  - - 1.0074
    - 2.7473
  - - -2.195
    - -0.5291
  - - 1.6153
    - -0.2842
  - - -2.5334
    - 0.0123
