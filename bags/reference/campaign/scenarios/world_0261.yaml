# generated world hard-1-261 (rover_bringup.worlds)
scenario:
  name: hard-1-261
  seed: 1473659359
  start:
  - 4.936
  - 9.8102
  - 0.714019
  goal:
  - 11.8928
  - 15.2844
  duration_s: 651.1
  rough_regions:
  - x_m: 7.9136
    y_m: 12.3562
    radius_m: 0.449
    strength_c_c: 2.2822
    sharpness_l_c: 40.0
  - x_m: 10.1732
    y_m: 14.6052
    radius_m: 0.9667
    strength_c_c: 2.0213
    sharpness_l_c: 40.0
  landmarks:
  - - 4.9608
    - 10.6607
  - - 6.874
    - 13.5722
  - - 7.8283
    - 14.0486
  - - 3.2367
    - 10.474
  - - 4.1218
    - 10.8969
  - - 11.7445
    - 12.0953
  - - 11.3827
    - 15.8541
  - - 6.1784
    - 13.9545
  - - 4.0238
    - 10.8687
  - - 4.3154
    - 10.623
  - - 8.8
    - 9.7646
