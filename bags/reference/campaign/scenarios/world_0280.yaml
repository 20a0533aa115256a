# generated world standard-1-280 (rover_bringup.worlds)
scenario:
  name: standard-1-280
  seed: 2053070563
  start:
  - 8.8103
  - 1.1624
  - -2.345746
  goal:
  - 2.4708
  - -5.0478
  duration_s: 652.5
  rough_regions:
  - x_m: 6.523
    y_m: -1.253
    radius_m: 0.3126
    strength_c_c: 2.4208
    sharpness_l_c: 40.0
  landmarks:
  - - 8.7991
    - -1.1604
  - - 4.6993
    - -1.3718
  - - 10.4904
    - -0.0874
  - - 5.7159
    - 1.1891
  - - 4.8961
    - -4.8258
  - - 5.4642
    - -0.0725
  - - 4.9835
    - -5.7029
