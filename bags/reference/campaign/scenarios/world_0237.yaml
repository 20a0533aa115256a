# generated world hard-1-237 (rover_bringup.worlds)
scenario:
  name: hard-1-237
  seed: 591317164
  start:
  - 9.0524
  - 5.0301
  - 0.147293
  goal:
  - 11.1408
  - -3.926
  duration_s: 671.8
  rough_regions:
  - x_m: 9.5477
    y_m: 2.5852
    radius_m: 0.4046
    strength_c_c: 1.3486
    sharpness_l_c: 40.0
  landmarks:
  - - 9.3915
    - 0.5412
  - - 10.7824
    - 5.9352
  - - 10.0199
    - 5.6003
  - - 9.579
    - -1.1791
  - - 10.1997
    - -4.5284
  - - 8.9922
    - -2.2802
  - - 13.0753
    - -2.8952
  - - 8.835
    - -3.8091
