# generated world standard-1-28 (rover_bringup.worlds)
scenario:
  name: standard-1-28
  seed: 464196177
  start:
  - 6.5115
  - 8.4316
  - 1.559167
  goal:
  - 6.5987
  - 15.9309
  duration_s: 570.0
  rough_regions:
  - x_m: 6.2466
    y_m: 11.2774
    radius_m: 0.8636
    strength_c_c: 2.0072
    sharpness_l_c: 40.0
  landmarks:
  - - 5.2995
    - 16.4665
  - - 5.8524
    - 9.6694
  - - 5.1712
    - 9.9599
  - - 8.5523
    - 15.2376
  - - 7.2346
    - 14.1484
  - - 8.9576
    - 16.3863
