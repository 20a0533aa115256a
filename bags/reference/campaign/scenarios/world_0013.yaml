# generated world hard-1-13 (rover_bringup.worlds)
scenario:
  name: hard-1-13
  seed: 462095000
  start:
  - 9.1653
  - 1.1084
  - -2.988397
  goal:
  - -0.1358
  - -1.3401
  duration_s: 697.1
  rough_regions:
  - x_m: 5.6399
    y_m: 0.3426
    radius_m: 0.3
    strength_c_c: 1.2512
    sharpness_l_c: 40.0
  - x_m: 4.062
    y_m: -0.4668
    radius_m: 0.6305
    strength_c_c: 2.0587
    sharpness_l_c: 40.0
  landmarks:
  - - 4.3641
    - 1.2248
  - - 6.9871
    - 3.034
  - - -1.1933
    - 0.0407
  - - 1.4031
    - -3.3806
  - - 4.5637
    - -1.6115
