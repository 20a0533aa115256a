# generated world standard-1-20 (rover_bringup.worlds)
scenario:
  name: standard-1-20
  seed: 410567684
  start:
  - 2.2344
  - 7.7196
  - 1.827502
  goal:
  - -4.6513
  - 9.5975
  duration_s: 548.2
  rough_regions:
  - x_m: -1.0153
    y_m: 8.8063
    radius_m: 0.4167
    strength_c_c: 1.4607
    sharpness_l_c: 40.0
  landmarks:
  - - 0.7364
    - 6.6035
  - - 3.2252
    - 9.2318
  - - -1.4438
    - 7.4982
  - - -4.1345
    - 11.1353
  - - -0.857
    - 6.2955
  - - 0.9077
    - 10.0773
  - - 1.9731
    - 9.8211
