# generated world standard-1-194 (rover_bringup.worlds)
scenario:
  name: standard-1-194
  seed: 608356974
  start:
  - 3.8109
  - 2.4806
  - 0.949304
  goal:
  - 6.9198
  - 6.4666
  duration_s: 423.3
  rough_regions:
  - x_m: 5.5023
    y_m: 4.6792
    radius_m: 0.3762
    strength_c_c: 2.0205
    sharpness_l_c: 40.0
  landmarks:
  - - 5.1819
    - 1.6869
  - - 6.936
    - 3.7058
  - - 5.3437
    - 3.3294
  - - 4.8918
    - 1.9522
