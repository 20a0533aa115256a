# generated world standard-1-122 (rover_bringup.worlds)
scenario:
  name: standard-1-122
  seed: 1861123694
  start:
  - 7.1507
  - 1.6483
  - -2.471889
  goal:
  - 2.4585
  - 0.9814
  duration_s: 404.4
  rough_regions:
  - x_m: 4.0812
    y_m: 1.2741
    radius_m: 0.7775
    strength_c_c: 2.2116
    sharpness_l_c: 40.0
  landmarks:
  - - 8.0038
    - 0.5523
  - - 2.4693
    - -0.1853
  - - 1.4492
    - 1.6808
  - - 7.1873
    - 4.0841
  - - 2.2341
    - 0.2094
  - - 7.2082
    - 3.9645
  - - 4.718
    - -1.1563
