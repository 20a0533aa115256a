# generated world standard-1-176 (rover_bringup.worlds)
scenario:
  name: standard-1-176
  seed: 407767059
  start:
  - 9.9662
  - 1.4275
  - 1.594443
  goal:
  - 3.5991
  - 5.3723
  duration_s: 569.4
  rough_regions:
  - x_m: 4.7573
    y_m: 4.9272
    radius_m: 0.395
    strength_c_c: 1.7972
    sharpness_l_c: 40.0
  - x_m: 6.7929
    y_m: 3.0324
    radius_m: 0.5561
    strength_c_c: 1.5263
    sharpness_l_c: 40.0
  landmarks:
  - - 10.578
    - 2.39
  - - 8.3929
    - 3.4912
  - - 8.3928
    - 3.4183
  - - 1.6106
    - 3.6667
  - - 8.7707
    - 4.7314
  - - 2.9051
    - 4.3667
  - - 6.397
    - 5.0568
  - - 10.6448
    - 3.9147
  - - 2.4436
    - 4.9725
