# generated world standard-1-34 (rover_bringup.worlds)
scenario:
  name: standard-1-34
  seed: 1716973323
  start:
  - 5.9977
  - 8.3391
  - -1.418012
  goal:
  - 7.1188
  - 1.0589
  duration_s: 562.0
  rough_regions:
  - x_m: 6.4728
    y_m: 4.9071
    radius_m: 0.5249
    strength_c_c: 1.7612
    sharpness_l_c: 40.0
  - x_m: 6.6195
    y_m: 3.2857
    radius_m: 0.5642
    strength_c_c: 1.2276
    sharpness_l_c: 40.0
  - x_m: 5.7239
    y_m: 6.7824
    radius_m: 0.882
    strength_c_c: 1.9441
    sharpness_l_c: 40.0
  landmarks:
  - - 4.8725
    - 9.0223
  - - 7.1836
    - 8.7179
  - - 7.4941
    - 5.135
  - - 6.9257
    - 7.4855
  - - 8.6707
    - 1.7727
