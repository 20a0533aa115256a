# generated world hard-1-251 (rover_bringup.worlds)
scenario:
  name: hard-1-251
  seed: 44027881
  start:
  - 2.3593
  - 6.4949
  - -2.796739
  goal:
  - -2.8475
  - 4.6246
  duration_s: 451.9
  rough_regions:
  - x_m: -0.0961
    y_m: 5.3876
    radius_m: 0.8045
    strength_c_c: 1.4502
    sharpness_l_c: 40.0
  landmarks:
  - - 2.1621
    - 7.4257
  - - -1.7848
    - 3.497
  - - -3.319
    - 5.937
