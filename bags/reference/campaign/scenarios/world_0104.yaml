# generated world standard-1-104 (rover_bringup.worlds)
scenario:
  name: standard-1-104
  seed: 2076222157
  start:
  - 4.9063
  - 5.4504
  - -2.602538
  goal:
  - -2.2065
  - 1.1959
  duration_s: 617.3
  rough_regions:
  - x_m: 0.6785
    y_m: 2.4206
    radius_m: 0.7841
    strength_c_c: 1.2162
    sharpness_l_c: 40.0
  - x_m: 2.9072
    y_m: 4.6008
    radius_m: 0.5676
    strength_c_c: 2.0889
    sharpness_l_c: 40.0
  landmarks:
  - - 4.5699
    - 2.4621
  - - -1.2483
    - 3.2735
  - - 1.2593
    - 0.7863
  - - -1.8621
    - 2.6939
  - - 5.8673
    - 5.1905
