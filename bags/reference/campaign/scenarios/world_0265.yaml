# generated world hard-1-265 (rover_bringup.worlds)
scenario:
  name: hard-1-265
  seed: 1552666792
  start:
  - 1.2943
  - 2.4803
  - -0.661221
  goal:
  - -2.2945
  - -6.6913
  duration_s: 710.9
  rough_regions:
  - x_m: -0.0052
    y_m: -1.385
    radius_m: 0.7504
    strength_c_c: 2.4782
    sharpness_l_c: 40.0
  landmarks:
  - - -0.3514
    - -7.4308
  - - -2.8841
    - -6.2427
  - - 1.9422
    - 0.2113
  - - -2.656
    - -2.2022
  - - 1.9681
    - 1.2802
  - - 0.252
    - -3.0517
