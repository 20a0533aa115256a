# generated world hard-1-249 (rover_bringup.worlds)
scenario:
  name: hard-1-249
  seed: 1915585018
  start:
  - 1.5671
  - 0.4063
  - -1.519101
  goal:
  - 2.0237
  - -8.4195
  duration_s: 650.3
  rough_regions:
  - x_m: 1.8481
    y_m: -7.2462
    radius_m: 0.3974
    strength_c_c: 1.5117
    sharpness_l_c: 40.0
  landmarks:
  - - 3.2601
    - -6.5986
  - - 0.696
    - -3.4723
  - - 2.6746
    - -7.0988
  - - 3.3444
    - -5.0213
  - - 4.0938
    - -8.9435
  - - 3.2897
    - -8.6827
  - - 2.8404
    - -4.1305
  - - -0.4315
    - -0.3403
  - - 3.9664
    - -6.0073
  - - -0.1625
    - -7.2058
