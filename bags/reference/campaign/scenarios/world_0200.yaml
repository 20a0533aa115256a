# generated world standard-1-200 (rover_bringup.worlds)
scenario:
  name: standard-1-200
  seed: 917146379
  start:
  - 9.2267
  - 3.4991
  - 1.558275
  goal:
  - 15.6074
  - 8.5613
  duration_s: 608.7
  rough_regions:
  - x_m: 11.1416
    y_m: 5.2591
    radius_m: 0.3627
    strength_c_c: 1.2074
    sharpness_l_c: 40.0
  - x_m: 13.2144
    y_m: 6.4954
    radius_m: 0.5057
    strength_c_c: 1.2006
    sharpness_l_c: 40.0
  landmarks:
  - - 14.0744
    - 5.4808
  - - 11.8505
    - 4.1685
  - - 10.8125
    - 1.7785
  - - 16.977
    - 8.4068
  - - 7.4739
    - 4.6339
  - - 13.4187
    - 8.7955
  - - 14.6541
    - 10.9605
  - - 10.1689
    - 7.2954
