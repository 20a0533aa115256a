# generated world standard-1-172 (rover_bringup.worlds)
scenario:
  name: standard-1-172
  seed: 592940699
  start:
  - 2.0518
  - 6.5099
  - -0.656545
  goal:
  - 8.3263
  - 1.6749
  duration_s: 595.3
  rough_regions:
  - x_m: 7.2062
    y_m: 2.1838
    radius_m: 0.7027
    strength_c_c: 2.2935
    sharpness_l_c: 40.0
  landmarks:
  - - 3.5904
    - 3.4237
  - - 8.0719
    - -0.2022
  - - 7.9096
    - 4.1006
  - - 4.9573
    - 5.9769
  - - 3.0072
    - 6.7546
  - - 5.3435
    - 2.2631
  - - 8.2031
    - 0.1405
  - - 0.6654
    - 5.7709
