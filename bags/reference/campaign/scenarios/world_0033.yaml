# generated world hard-1-33 (rover_bringup.worlds)
scenario:
  name: hard-1-33
  seed: 248129187
  start:
  - 3.3883
  - 6.3552
  - 2.043201
  goal:
  - -0.5996
  - 14.1594
  duration_s: 645.8
  rough_regions:
  - x_m: 0.0129
    y_m: 13.0385
    radius_m: 0.7031
    strength_c_c: 1.6843
    sharpness_l_c: 40.0
  - x_m: 1.312
    y_m: 9.4043
    radius_m: 0.8499
    strength_c_c: 2.3318
    sharpness_l_c: 40.0
  - x_m: 2.5199
    y_m: 7.493
    radius_m: 0.5826
    strength_c_c: 2.1009
    sharpness_l_c: 40.0
  landmarks:
  - - 1.6771
    - 7.653
  - - 4.1209
    - 8.462
  - - 1.3515
    - 5.7149
  - - 5.2672
    - 7.2482
  - - 1.2998
    - 15.3693
  - - 2.7788
    - 10.1577
  - - -0.3258
    - 15.3715
  - - 1.8099
    - 13.5563
  - - 4.6213
    - 6.8077
