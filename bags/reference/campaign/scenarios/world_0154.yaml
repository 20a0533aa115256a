# generated world standard-1-154 (rover_bringup.worlds)
scenario:
  name: standard-1-154
  seed: 1278682394
  start:
  - 5.9634
  - 0.4464
  - -2.141773
  goal:
  - 1.2541
  - -6.8851
  duration_s: 642.8
  rough_regions:
  - x_m: 2.7638
    y_m: -3.7724
    radius_m: 0.7941
    strength_c_c: 2.0794
    sharpness_l_c: 40.0
  landmarks:
  - - 2.9266
    - -0.7384
  - - 4.2144
    - -5.3077
  - - -0.8745
    - -5.9562
  - - 7.3147
    - 0.6593
  - - 4.8726
    - -3.9831
  - - 6.7211
    - -1.8251
  - - 4.5037
    - -3.8273
