# generated world standard-1-216 (rover_bringup.worlds)
scenario:
  name: standard-1-216
  seed: 975726490
  start:
  - 8.1864
  - 9.6275
  - -1.141826
  goal:
  - 9.8574
  - 3.2073
  duration_s: 518.0
  rough_regions:
  - x_m: 8.9105
    y_m: 7.4109
    radius_m: 0.8809
    strength_c_c: 1.348
    sharpness_l_c: 40.0
  landmarks:
  - - 6.0689
    - 9.492
  - - 6.8588
    - 5.6394
  - - 9.2094
    - 10.0339
  - - 10.3345
    - 7.3211
