# generated world standard-1-62 (rover_bringup.worlds)
scenario:
  name: standard-1-62
  seed: 450967738
  start:
  - 6.8199
  - 3.2598
  - -3.039105
  goal:
  - 0.7875
  - 3.4166
  duration_s: 482.1
  rough_regions:
  - x_m: 1.8967
    y_m: 3.2228
    radius_m: 0.329
    strength_c_c: 1.6656
    sharpness_l_c: 40.0
  - x_m: 4.8144
    y_m: 3.2602
    radius_m: 0.7208
    strength_c_c: 1.7882
    sharpness_l_c: 40.0
  landmarks:
  - - 1.7501
    - 2.1905
  - - 2.8514
    - 2.6193
  - - 2.104
    - 2.435
  - - 6.05
    - 1.6311
  - - -0.2171
    - 2.6307
