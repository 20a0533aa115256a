# generated world standard-1-256 (rover_bringup.worlds)
scenario:
  name: standard-1-256
  seed: 1598863193
  start:
  - 2.3978
  - 5.0849
  - -0.195426
  goal:
  - 6.8882
  - 4.196
  duration_s: 394.7
  rough_regions:
  - x_m: 5.0274
    y_m: 4.3634
    radius_m: 0.4323
    strength_c_c: 2.359
    sharpness_l_c: 40.0
  landmarks:
  - - 3.9511
    - 2.9364
  - - 2.1869
    - 4.1465
  - - 4.1255
    - 6.3907
  - - 3.13
    - 5.752
  - - 4.3043
    - 7.1081
