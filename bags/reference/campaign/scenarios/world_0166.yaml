# generated world standard-1-166 (rover_bringup.worlds)
scenario:
  name: standard-1-166
  seed: 1435422895
  start:
  - 1.1753
  - 9.4229
  - -2.518931
  goal:
  - -2.5524
  - 6.7467
  duration_s: 395.3
  rough_regions:
  - x_m: -1.6136
    y_m: 7.7976
    radius_m: 0.5145
    strength_c_c: 2.1537
    sharpness_l_c: 40.0
  landmarks:
  - - -2.8092
    - 8.7787
  - - -0.4081
    - 6.1497
  - - 0.913
    - 8.135
