# generated world standard-1-244 (rover_bringup.worlds)
scenario:
  name: standard-1-244
  seed: 458323586
  start:
  - 0.0381
  - 7.2817
  - 2.483675
  goal:
  - -5.3321
  - 11.4316
  duration_s: 527.2
  rough_regions:
  - x_m: -4.7179
    y_m: 10.4131
    radius_m: 0.772
    strength_c_c: 2.4183
    sharpness_l_c: 40.0
  landmarks:
  - - -5.029
    - 8.3077
  - - -1.513
    - 10.2083
  - - -5.6342
    - 9.7041
  - - -6.5762
    - 10.4622
  - - -3.0702
    - 7.7491
  - - -1.0869
    - 9.6284
  - - -0.7984
    - 9.8766
