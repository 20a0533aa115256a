# generated world standard-1-6 (rover_bringup.worlds)
scenario:
  name: standard-1-6
  seed: 1128036806
  start:
  - 9.1462
  - 8.0681
  - 1.357119
  goal:
  - 5.1605
  - 11.3272
  duration_s: 428.9
  rough_regions:
  - x_m: 6.1867
    y_m: 10.7669
    radius_m: 0.4521
    strength_c_c: 1.8717
    sharpness_l_c: 40.0
  landmarks:
  - - 4.4851
    - 10.3134
  - - 5.0801
    - 9.4657
  - - 5.5042
    - 9.5349
  - - 7.9822
    - 7.7996
  - - 4.7482
    - 10.2116
  - - 7.2258
    - 11.822
  - - 6.5645
    - 12.5815
  - - 7.3281
    - 7.332
  - - 6.0193
    - 8.4456
