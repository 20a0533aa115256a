# generated world standard-1-44 (rover_bringup.worlds)
scenario:
  name: standard-1-44
  seed: 1007473272
  start:
  - 3.7749
  - 9.2682
  - 1.959633
  goal:
  - -3.8662
  - 13.2053
  duration_s: 635.7
  rough_regions:
  - x_m: -2.3747
    y_m: 12.7814
    radius_m: 0.6182
    strength_c_c: 2.4128
    sharpness_l_c: 40.0
  landmarks:
  - - -0.9719
    - 13.0096
  - - 0.9974
    - 12.9817
  - - 2.2888
    - 8.2709
  - - 1.973
    - 8.446
  - - 2.3122
    - 8.9236
  - - 3.7619
    - 7.4384
  - - -5.0008
    - 11.8686
