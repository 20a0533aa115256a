# generated world hard-1-67 (rover_bringup.worlds)
scenario:
  name: hard-1-67
  seed: 237879015
  start:
  - 6.102
  - 5.4059
  - -0.060397
  goal:
  - 8.5077
  - -1.0574
  duration_s: 533.8
  rough_regions:
  - x_m: 7.8397
    y_m: 0.7175
    radius_m: 0.9414
    strength_c_c: 2.1556
    sharpness_l_c: 40.0
  - x_m: 6.3137
    y_m: 3.3409
    radius_m: 0.9561
    strength_c_c: 1.4165
    sharpness_l_c: 40.0
  landmarks:
  - - 9.4543
    - 0.4593
  - - 9.7189
    - 0.7126
  - - 7.8085
    - 4.7655
  - - 6.1417
    - 0.5034
  - - 10.3866
    - 0.5321
  - - 4.9505
    - 1.8503
  - - 8.1142
    - 4.2939
  - - 5.2462
    - 3.4356
  - - 10.7426
    - -0.7501
  - - 8.9763
    - 2.5418
  - - 9.7453
    - -0.9724
