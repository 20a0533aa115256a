# generated world standard-1-14 (rover_bringup.worlds)
scenario:
  name: standard-1-14
  seed: 255833979
  start:
  - 3.6439
  - 1.1167
  - 0.38932
  goal:
  - 10.7858
  - 4.0468
  duration_s: 583.2
  rough_regions:
  - x_m: 7.3906
    y_m: 2.6077
    radius_m: 0.4993
    strength_c_c: 2.1879
    sharpness_l_c: 40.0
  landmarks:
  - - 4.1262
    - 2.4127
  - - 10.1155
    - 1.7484
  - - 9.2872
    - 4.254
  - - 11.0104
    - 5.3271
  - - 10.5885
    - 1.3596
