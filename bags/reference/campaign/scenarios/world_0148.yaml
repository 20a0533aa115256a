# generated world standard-1-148 (rover_bringup.worlds)
scenario:
  name: standard-1-148
  seed: 1769396601
  start:
  - 7.9458
  - 9.2109
  - 1.35629
  goal:
  - 12.702
  - 11.5141
  duration_s: 437.1
  rough_regions:
  - x_m: 9.3692
    y_m: 9.974
    radius_m: 0.4617
    strength_c_c: 1.5121
    sharpness_l_c: 40.0
  - x_m: 11.0867
    y_m: 11.0194
    radius_m: 0.7073
    strength_c_c: 1.4703
    sharpness_l_c: 40.0
  landmarks:
  - - 10.6962
    - 9.6512
  - - 12.105
    - 12.0284
  - - 11.8073
    - 13.4998
  - - 12.1389
    - 9.3464
  - - 6.6601
    - 11.0699
  - - 11.2456
    - 11.8718
  - - 11.5336
    - 12.175
