# generated world standard-1-136 (rover_bringup.worlds)
scenario:
  name: standard-1-136
  seed: 745475579
  start:
  - 9.1689
  - 0.0062
  - 1.384327
  goal:
  - 15.1906
  - -0.9668
  duration_s: 486.0
  rough_regions:
  - x_m: 12.2533
    y_m: -0.4591
    radius_m: 0.3506
    strength_c_c: 2.0621
    sharpness_l_c: 40.0
  landmarks:
  - - 12.0647
    - 1.4427
  - - 10.2065
    - -0.9041
  - - 9.1469
    - -0.6152
  - - 9.5068
    - 2.0346
  - - 13.6947
    - 0.722
  - - 14.7131
    - 0.5545
  - - 9.7656
    - 2.1259
  - - 14.5135
    - -2.5354
  - - 13.834
    - 1.2922
