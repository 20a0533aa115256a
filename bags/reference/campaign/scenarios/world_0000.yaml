# generated world standard-1-0 (rover_bringup.worlds)
scenario:
  name: standard-1-0
  seed: 1986274267
  start:
  - 9.5046
  - 1.4416
  - 2.948466
  goal:
  - 3.0525
  - 3.5987
  duration_s: 528.2
  rough_regions:
  - x_m: 6.5651
    y_m: 2.3744
    radius_m: 0.7966
    strength_c_c: 1.2358
    sharpness_l_c: 40.0
  landmarks:
  - - 3.6475
    - 1.689
  - - 3.4976
    - 2.2099
  - - 8.9008
    - 0.2032
  - - 7.6207
    - -0.0645
  - - 7.1833
    - 4.8151
