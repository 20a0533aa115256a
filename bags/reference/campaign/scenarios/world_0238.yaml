# generated world standard-1-238 (rover_bringup.worlds)
scenario:
  name: standard-1-238
  seed: 1357528766
  start:
  - 9.6213
  - 4.5766
  - 1.360096
  goal:
  - 9.058
  - 13.0232
  duration_s: 627.9
  rough_regions:
  - x_m: 9.2279
    y_m: 11.944
    radius_m: 0.5663
    strength_c_c: 1.7293
    sharpness_l_c: 40.0
  - x_m: 8.9728
    y_m: 10.6886
    radius_m: 0.4056
    strength_c_c: 1.4007
    sharpness_l_c: 40.0
  landmarks:
  - - 11.4337
    - 6.6586
  - - 8.1385
    - 13.6277
  - - 11.4391
    - 11.8811
