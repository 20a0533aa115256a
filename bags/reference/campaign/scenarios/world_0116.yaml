# generated world standard-1-116 (rover_bringup.worlds)
scenario:
  name: standard-1-116
  seed: 597704994
  start:
  - 9.5619
  - 9.8948
  - 1.626857
  goal:
  - 9.8459
  - 14.9505
  duration_s: 423.8
  rough_regions:
  - x_m: 10.0496
    y_m: 13.6257
    radius_m: 0.7783
    strength_c_c: 1.8247
    sharpness_l_c: 40.0
  - x_m: 9.9252
    y_m: 11.5378
    radius_m: 0.6475
    strength_c_c: 1.6034
    sharpness_l_c: 40.0
  landmarks:
  - - 8.1234
    - 13.9929
  - - 10.1995
    - 10.5267
  - - 8.4238
    - 15.1247
  - - 8.4329
    - 15.829
