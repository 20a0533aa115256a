# generated world standard-1-92 (rover_bringup.worlds)
scenario:
  name: standard-1-92
  seed: 1263960685
  start:
  - 7.3223
  - 1.2944
  - 1.933689
  goal:
  - 5.6269
  - 7.2783
  duration_s: 493.2
  rough_regions:
  - x_m: 6.5191
    y_m: 4.6194
    radius_m: 0.5637
    strength_c_c: 1.5905
    sharpness_l_c: 40.0
  landmarks:
  - - 4.9794
    - 3.524
  - - 7.9232
    - 5.7268
  - - 4.4859
    - 5.1454
  - - 8.4166
    - 2.4092
  - - 7.5325
    - 5.4417
  - - 6.467
    - 1.9104
  - - 3.7274
    - 5.9305
