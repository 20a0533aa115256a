# generated world standard-1-282 (rover_bringup.worlds)
scenario:
  name: standard-1-282
  seed: 1578800881
  start:
  - 7.2414
  - 0.754
  - 0.955149
  goal:
  - 7.6327
  - 8.2982
  duration_s: 573.3
  rough_regions:
  - x_m: 7.6726
    y_m: 7.1564
    radius_m: 0.5991
    strength_c_c: 2.1519
    sharpness_l_c: 40.0
  - x_m: 7.0853
    y_m: 3.6565
    radius_m: 0.8282
    strength_c_c: 1.576
    sharpness_l_c: 40.0
  landmarks:
  - - 8.66
    - 6.8109
  - - 9.493
    - 7.4715
  - - 9.8508
    - 5.9825
  - - 4.9778
    - 5.3657
