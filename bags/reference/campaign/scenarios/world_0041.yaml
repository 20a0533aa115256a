# generated world hard-1-41 (rover_bringup.worlds)
scenario:
  name: hard-1-41
  seed: 867653989
  start:
  - 3.5484
  - 5.5491
  - -0.839687
  goal:
  - 7.9756
  - 8.9436
  duration_s: 454.7
  rough_regions:
  - x_m: 7.0793
    y_m: 7.9504
    radius_m: 0.8146
    strength_c_c: 2.3843
    sharpness_l_c: 40.0
  - x_m: 5.4966
    y_m: 6.7902
    radius_m: 0.8263
    strength_c_c: 1.744
    sharpness_l_c: 40.0
  landmarks:
  - - 5.9963
    - 9.9206
  - - 3.5542
    - 7.3695
  - - 4.7913
    - 9.5782
  - - 2.5761
    - 7.5668
  - - 5.2311
    - 4.1984
  - - 8.3074
    - 6.3185
  - - 7.6371
    - 6.6562
