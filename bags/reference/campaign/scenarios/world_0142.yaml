# generated world standard-1-142 (rover_bringup.worlds)
scenario:
  name: standard-1-142
  seed: 1013755299
  start:
  - 9.1147
  - 1.2523
  - -0.700734
  goal:
  - 14.9386
  - -3.6604
  duration_s: 577.2
  rough_regions:
  - x_m: 10.9668
    y_m: -0.2378
    radius_m: 0.3678
    strength_c_c: 1.6534
    sharpness_l_c: 40.0
  landmarks:
  - - 8.4528
    - -0.275
  - - 12.4349
    - 0.0419
  - - 10.0344
    - 2.9454
  - - 9.2447
    - -1.5921
  - - 12.6942
    - 0.4545
  - - 12.1056
    - 0.7136
