# generated world hard-1-185 (rover_bringup.worlds)
scenario:
  name: hard-1-185
  seed: 1235404147
  start:
  - 9.6501
  - 2.3024
  - 1.902713
  goal:
  - 7.0338
  - 9.8933
  duration_s: 601.7
  rough_regions:
  - x_m: 9.0608
    y_m: 4.9271
    radius_m: 0.9171
    strength_c_c: 2.3484
    sharpness_l_c: 40.0
  landmarks:
  - - 5.7514
    - 8.3124
  - - 11.0233
    - 2.9815
  - - 8.1977
    - 1.7735
  - - 5.2753
    - 9.9699
  - - 11.8741
    - 2.2041
  - - 8.6675
    - 1.0083
  - - 10.3202
    - 4.6154
