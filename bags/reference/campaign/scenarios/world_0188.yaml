# generated world standard-1-188 (rover_bringup.worlds)
scenario:
  name: standard-1-188
  seed: 1814638724
  start:
  - 8.4102
  - 1.3743
  - 3.012807
  goal:
  - 1.4169
  - 2.2799
  duration_s: 543.1
  rough_regions:
  - x_m: 7.2041
    y_m: 1.6266
    radius_m: 0.866
    strength_c_c: 1.9185
    sharpness_l_c: 40.0
  - x_m: 5.2519
    y_m: 1.7098
    radius_m: 0.5476
    strength_c_c: 1.5565
    sharpness_l_c: 40.0
  landmarks:
  - - 4.8602
    - 0.4254
  - - 6.9016
    - 3.0512
  - - 7.3665
    - -0.0006
