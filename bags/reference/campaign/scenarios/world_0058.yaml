# generated world standard-1-58 (rover_bringup.worlds)
scenario:
  name: standard-1-58
  seed: 1300089494
  start:
  - 6.8025
  - 6.3141
  - -2.624284
  goal:
  - 10.5248
  - -1.3423
  duration_s: 630.8
  rough_regions:
  - x_m: 8.7928
    y_m: 2.3457
    radius_m: 0.3709
    strength_c_c: 2.4629
    sharpness_l_c: 40.0
  landmarks:
  - - 9.3887
    - 5.5715
  - - 10.0496
    - 1.3479
  - - 8.2755
    - 5.8201
  - - 11.0973
    - -1.1136
  - - 5.8906
    - 4.5963
