# generated world standard-1-226 (rover_bringup.worlds)
scenario:
  name: standard-1-226
  seed: 1911749887
  start:
  - 9.7447
  - 2.0401
  - 0.918151
  goal:
  - 7.7821
  - 9.4111
  duration_s: 577.7
  rough_regions:
  - x_m: 9.2613
    y_m: 3.9782
    radius_m: 0.4696
    strength_c_c: 1.7583
    sharpness_l_c: 40.0
  landmarks:
  - - 8.9958
    - 10.5588
  - - 8.5348
    - 3.8469
  - - 7.6875
    - 1.498
  - - 5.3984
    - 9.4039
  - - 6.8588
    - 10.0298
  - - 6.5638
    - 5.8007
