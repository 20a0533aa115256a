# generated world hard-1-97 (rover_bringup.worlds)
scenario:
  name: hard-1-97
  seed: 88213027
  start:
  - 8.1679
  - 3.4039
  - -0.78612
  goal:
  - 12.4409
  - -0.8753
  duration_s: 482.8
  rough_regions:
  - x_m: 11.4222
    y_m: -0.0114
    radius_m: 0.4778
    strength_c_c: 1.3674
    sharpness_l_c: 40.0
  landmarks:
  - - 13.3933
    - -0.7896
  - - 8.8151
    - -0.6977
  - - 9.3346
    - 1.2069
  - - 6.7774
    - 2.0245
  - - 8.7854
    - 4.1462
  - - 10.6815
    - -1.0656
  - - 9.6439
    - 0.1732
