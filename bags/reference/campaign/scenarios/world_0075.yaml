# generated world hard-1-75 (rover_bringup.worlds)
scenario:
  name: hard-1-75
  seed: 763291387
  start:
  - 0.2796
  - 4.8323
  - 2.189072
  goal:
  - -3.0818
  - 4.37
  duration_s: 323.6
  rough_regions:
  - x_m: -1.6594
    y_m: 4.5192
    radius_m: 0.3469
    strength_c_c: 1.4424
    sharpness_l_c: 40.0
  landmarks:
  - - -0.4503
    - 5.3795
  - - -3.2171
    - 3.1882
  - - -3.1783
    - 2.7418
  - - -0.4789
    - 3.3666
  - - -2.0132
    - 2.5174
  - - -2.7655
    - 3.5907
  - - -3.5168
    - 6.6107
  - - -1.2747
    - 6.6479
  - - -1.3809
    - 5.2872
  - - -3.3742
    - 5.3314
