# generated world standard-1-12 (rover_bringup.worlds)
scenario:
  name: standard-1-12
  seed: 1275688331
  start:
  - 4.8834
  - 0.3624
  - -1.820459
  goal:
  - 3.2201
  - -6.9747
  duration_s: 571.4
  rough_regions:
  - x_m: 3.8103
    y_m: -5.7929
    radius_m: 0.6537
    strength_c_c: 1.2392
    sharpness_l_c: 40.0
  - x_m: 4.3645
    y_m: -1.0175
    radius_m: 0.3683
    strength_c_c: 2.3508
    sharpness_l_c: 40.0
  landmarks:
  - - 5.8488
    - -6.1867
  - - 2.2791
    - -7.0586
  - - 5.8207
    - -3.4682
  - - 1.6424
    - -6.5941
  - - 6.1912
    - -2.775
  - - 3.0897
    - 1.6628
  - - 2.5273
    - -1.6949
