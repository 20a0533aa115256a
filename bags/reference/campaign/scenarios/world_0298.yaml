# generated world standard-1-298 (rover_bringup.worlds)
scenario:
  name: standard-1-298
  seed: 1686891400
  start:
  - 1.3847
  - 0.8707
  - 1.309365
  goal:
  - 2.6783
  - 5.7053
  duration_s: 420.3
  rough_regions:
  - x_m: 2.5502
    y_m: 4.1028
    radius_m: 0.6892
    strength_c_c: 2.054
    sharpness_l_c: 40.0
  landmarks:
  - - 3.4853
    - 5.4694
  - - 0.4382
    - 0.2514
  - - 0.4879
    - 6.3131
  - - 0.068
    - 1.4876
