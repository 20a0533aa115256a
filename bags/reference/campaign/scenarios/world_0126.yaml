# generated world standard-1-126 (rover_bringup.worlds)
scenario:
  name: standard-1-126
  seed: 306944441
  start:
  - 8.6533
  - 5.4653
  - 0.276575
  goal:
  - 14.2485
  - 9.772
  duration_s: 543.6
  rough_regions:
  - x_m: 11.62
    y_m: 7.4887
    radius_m: 0.5442
    strength_c_c: 2.4606
    sharpness_l_c: 40.0
  - x_m: 13.3954
    y_m: 9.1453
    radius_m: 0.3569
    strength_c_c: 1.9814
    sharpness_l_c: 40.0
  landmarks:
  - - 9.2997
    - 4.8858
  - - 15.946
    - 9.0703
  - - 8.9638
    - 8.1006
  - - 7.0324
    - 7.3721
  - - 10.4933
    - 8.0668
  - - 9.2213
    - 4.551
