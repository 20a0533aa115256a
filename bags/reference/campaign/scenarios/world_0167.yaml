# generated world hard-1-167 (rover_bringup.worlds)
scenario:
  name: hard-1-167
  seed: 1699301686
  start:
  - 4.2404
  - 4.2529
  - 2.969191
  goal:
  - 1.5513
  - 8.3673
  duration_s: 414.9
  rough_regions:
  - x_m: 2.8828
    y_m: 6.2009
    radius_m: 0.487
    strength_c_c: 1.5131
    sharpness_l_c: 40.0
  landmarks:
  - - 4.9571
    - 7.5001
  - - 0.0921
    - 7.8177
  - - 3.3839
    - 7.5232
  - - 3.6033
    - 2.8098
  - - 4.9026
    - 5.1859
  - - 3.6001
    - 6.7312
  - - 5.1398
    - 7.4188
  - - 1.1029
    - 7.9342
  - - 4.5322
    - 7.328
  - - 4.0819
    - 6.1898
