# generated world standard-1-132 (rover_bringup.worlds)
scenario:
  name: standard-1-132
  seed: 1248006705
  start:
  - 5.3226
  - 0.8422
  - -0.879531
  goal:
  - 2.2651
  - -5.1969
  duration_s: 526.1
  rough_regions:
  - x_m: 4.8882
    y_m: -0.4026
    radius_m: 0.6216
    strength_c_c: 2.0976
    sharpness_l_c: 40.0
  - x_m: 3.6775
    y_m: -2.1359
    radius_m: 0.5618
    strength_c_c: 2.224
    sharpness_l_c: 40.0
  landmarks:
  - - 2.9916
    - -1.1402
  - - 3.6528
    - -5.18
  - - 2.767
    - -5.8972
