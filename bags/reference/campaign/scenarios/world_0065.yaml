# generated world hard-1-65 (rover_bringup.worlds)
scenario:
  name: hard-1-65
  seed: 1135287896
  start:
  - 0.5498
  - 2.5562
  - -0.632432
  goal:
  - 5.5656
  - 0.1065
  duration_s: 454.9
  rough_regions:
  - x_m: 4.0808
    y_m: 0.6739
    radius_m: 0.7342
    strength_c_c: 2.4937
    sharpness_l_c: 40.0
  - x_m: 1.8718
    y_m: 2.0731
    radius_m: 0.9672
    strength_c_c: 1.603
    sharpness_l_c: 40.0
  landmarks:
  - - -0.1569
    - 0.5961
  - - 3.2112
    - 0.1596
  - - 3.1352
    - 0.605
  - - 4.0129
    - -1.9174
  - - 4.3727
    - 2.1594
  - - 2.5825
    - -0.0764
  - - 1.8071
    - -0.0311
  - - 5.3347
    - -2.3084
  - - 2.3116
    - -0.7713
  - - 1.3858
    - 1.0147
