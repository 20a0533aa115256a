# generated world standard-1-202 (rover_bringup.worlds)
scenario:
  name: standard-1-202
  seed: 223688900
  start:
  - 8.9498
  - 2.7699
  - 0.867043
  goal:
  - 14.9188
  - 2.6924
  duration_s: 478.2
  rough_regions:
  - x_m: 10.1963
    y_m: 2.9432
    radius_m: 0.8433
    strength_c_c: 1.3161
    sharpness_l_c: 40.0
  landmarks:
  - - 8.8549
    - 1.113
  - - 10.6552
    - 4.924
  - - 9.8403
    - 4.1753
  - - 11.6608
    - 1.681
