# generated world standard-1-234 (rover_bringup.worlds)
scenario:
  name: standard-1-234
  seed: 296195473
  start:
  - 9.5997
  - 9.4061
  - 2.694466
  goal:
  - 7.3476
  - 14.3641
  duration_s: 446.7
  rough_regions:
  - x_m: 8.1543
    y_m: 13.3952
    radius_m: 0.6446
    strength_c_c: 2.2251
    sharpness_l_c: 40.0
  landmarks:
  - - 8.0079
    - 9.0019
  - - 5.9953
    - 11.6853
  - - 10.1705
    - 13.9151
  - - 7.9462
    - 15.191
  - - 8.8457
    - 16.0953
  - - 6.9314
    - 13.073
  - - 6.8392
    - 13.7594
  - - 9.6066
    - 12.5701
