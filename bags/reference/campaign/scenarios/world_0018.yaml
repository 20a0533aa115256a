# generated world standard-1-18 (rover_bringup.worlds)
scenario:
  name: standard-1-18
  seed: 850551102
  start:
  - 4.3886
  - 4.1256
  - -0.883976
  goal:
  - 7.6834
  - 0.1076
  duration_s: 431.8
  rough_regions:
  - x_m: 5.4156
    y_m: 2.895
    radius_m: 0.3206
    strength_c_c: 2.161
    sharpness_l_c: 40.0
  landmarks:
  - - 5.1345
    - 0.9616
  - - 8.9756
    - 0.8799
  - - 4.3802
    - 5.4109
  - - 3.0408
    - 3.8665
  - - 2.1392
    - 3.1232
