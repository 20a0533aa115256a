# generated world standard-1-150 (rover_bringup.worlds)
scenario:
  name: standard-1-150
  seed: 2022985002
  start:
  - 0.8562
  - 3.4065
  - 1.261041
  goal:
  - -2.6329
  - 8.9199
  duration_s: 511.5
  rough_regions:
  - x_m: -0.7704
    y_m: 6.0013
    radius_m: 0.4212
    strength_c_c: 2.4008
    sharpness_l_c: 40.0
  landmarks:
  - - -0.7632
    - 10.2164
  - - -0.5614
    - 4.1166
  - - 2.131
    - 5.6103
  - - 0.067
    - 5.8805
  - - -2.897
    - 5.4716
  - - -1.9346
    - 3.7628
  - - -0.1301
    - 6.5156
  - - -4.4065
    - 8.9114
