# generated world hard-1-129 (rover_bringup.worlds)
scenario:
  name: hard-1-129
  seed: 1276275662
  start:
  - 3.5467
  - 7.3436
  - -3.110094
  goal:
  - 1.1303
  - 9.5005
  duration_s: 314.3
  rough_regions:
  - x_m: 1.9693
    y_m: 8.5873
    radius_m: 0.7753
    strength_c_c: 2.412
    sharpness_l_c: 40.0
  landmarks:
  - - 3.1213
    - 9.4607
  - - 2.0725
    - 7.0667
  - - 1.8087
    - 11.4008
  - - 4.2407
    - 9.2951
  - - 3.5391
    - 10.6598
  - - 3.2071
    - 10.3224
  - - 1.8302
    - 10.4927
  - - 2.5193
    - 9.1391
