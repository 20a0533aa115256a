# generated world standard-1-246 (rover_bringup.worlds)
scenario:
  name: standard-1-246
  seed: 1150572278
  start:
  - 5.3462
  - 2.4235
  - -0.249987
  goal:
  - 11.5863
  - 0.8302
  duration_s: 506.4
  rough_regions:
  - x_m: 10.2712
    y_m: 1.2953
    radius_m: 0.427
    strength_c_c: 1.9451
    sharpness_l_c: 40.0
  landmarks:
  - - 8.0563
    - 0.0661
  - - 5.8073
    - 3.9278
  - - 11.5936
    - 1.5536
  - - 10.1597
    - 2.1688
  - - 9.7544
    - 3.2739
  - - 7.8694
    - 3.8376
  - - 10.5898
    - 2.8593
  - - 11.6156
    - -1.2966
