# generated world hard-1-145 (rover_bringup.worlds)
scenario:
  name: hard-1-145
  seed: 2111743331
  start:
  - 2.1944
  - 9.8668
  - 2.311998
  goal:
  - 6.4571
  - 14.1407
  duration_s: 482.2
  rough_regions:
  - x_m: 4.8377
    y_m: 12.3717
    radius_m: 0.3928
    strength_c_c: 2.2355
    sharpness_l_c: 40.0
  landmarks:
  - - 5.7929
    - 15.6694
  - - 6.1989
    - 12.1046
  - - 2.7349
    - 11.768
  - - 8.3769
    - 13.2659
  - - 2.7719
    - 11.8229
  - - 4.1285
    - 15.0434
