# generated world hard-1-197 (rover_bringup.worlds)
scenario:
  name: hard-1-197
  seed: 1505855887
  start:
  - 4.0844
  - 1.1778
  - -0.403753
  goal:
  - 9.066
  - -0.9505
  duration_s: 445.0
  rough_regions:
  - x_m: 6.5808
    y_m: 0.2925
    radius_m: 0.354
    strength_c_c: 2.112
    sharpness_l_c: 40.0
  landmarks:
  - - 7.7939
    - -1.2466
  - - 4.1435
    - -0.4479
  - - 5.6746
    - 1.55
  - - 5.3687
    - -1.8919
  - - 6.5959
    - 1.6721
  - - 10.2761
    - 0.1699
  - - 3.9192
    - -0.0484
  - - 7.5454
    - 1.2448
  - - 6.1617
    - -0.708
  - - 9.1609
    - -3.1453
