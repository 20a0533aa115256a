# generated world hard-1-59 (rover_bringup.worlds)
scenario:
  name: hard-1-59
  seed: 1957060401
  start:
  - 3.6863
  - 1.9047
  - 1.573047
  goal:
  - 0.3362
  - 3.8368
  duration_s: 352.0
  rough_regions:
  - x_m: 1.9676
    y_m: 2.7667
    radius_m: 0.7369
    strength_c_c: 1.4805
    sharpness_l_c: 40.0
  landmarks:
  - - 3.3262
    - 1.0041
  - - 1.9844
    - 0.1014
  - - 0.1841
    - 2.8805
  - - 1.1514
    - 5.8813
  - - 3.8243
    - 4.4621
  - - 3.1967
    - 0.1725
  - - -0.8324
    - 1.6474
