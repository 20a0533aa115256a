# generated world hard-1-57 (rover_bringup.worlds)
scenario:
  name: hard-1-57
  seed: 1680956374
  start:
  - 9.901
  - 7.5327
  - -0.471602
  goal:
  - 12.7287
  - 8.6091
  duration_s: 301.5
  rough_regions:
  - x_m: 11.6166
    y_m: 7.7546
    radius_m: 0.7575
    strength_c_c: 1.9875
    sharpness_l_c: 40.0
  landmarks:
  - - 13.7068
    - 7.4872
  - - 11.3737
    - 7.0049
  - - 12.0521
    - 7.4563
  - - 12.3278
    - 7.1389
  - - 10.6193
    - 6.7691
  - - 13.0079
    - 10.2802
  - - 11.4311
    - 5.7322
  - - 10.7717
    - 10.0942
