# generated world standard-1-230 (rover_bringup.worlds)
scenario:
  name: standard-1-230
  seed: 1160652956
  start:
  - 0.9861
  - 4.5193
  - -1.178886
  goal:
  - 3.1067
  - -0.6118
  duration_s: 453.1
  rough_regions:
  - x_m: 2.4995
    y_m: 1.4849
    radius_m: 0.4236
    strength_c_c: 1.3235
    sharpness_l_c: 40.0
  landmarks:
  - - -0.8498
    - 3.085
  - - 2.1357
    - 4.3659
  - - 2.0655
    - 3.8556
  - - 1.8788
    - -0.0081
  - - 4.786
    - 1.7295
  - - 2.7688
    - 6.3137
  - - -0.3364
    - 3.6289
