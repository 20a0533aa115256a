# generated world standard-1-224 (rover_bringup.worlds)
scenario:
  name: standard-1-224
  seed: 674454419
  start:
  - 6.7507
  - 4.2125
  - 1.183186
  goal:
  - 9.0277
  - 9.7898
  duration_s: 481.5
  rough_regions:
  - x_m: 7.5645
    y_m: 5.2626
    radius_m: 0.6922
    strength_c_c: 2.1281
    sharpness_l_c: 40.0
  - x_m: 8.5789
    y_m: 7.9109
    radius_m: 0.663
    strength_c_c: 2.0112
    sharpness_l_c: 40.0
  landmarks:
  - - 5.1586
    - 6.4414
  - - 10.1444
    - 8.4354
  - - 11.3354
    - 9.0448
