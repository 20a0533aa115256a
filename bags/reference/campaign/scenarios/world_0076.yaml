# generated world standard-1-76 (rover_bringup.worlds)
scenario:
  name: standard-1-76
  seed: 2063822022
  start:
  - 8.507
  - 3.8097
  - 3.026014
  goal:
  - 2.5501
  - 9.1559
  duration_s: 600.3
  rough_regions:
  - x_m: 3.5666
    y_m: 8.6216
    radius_m: 0.8175
    strength_c_c: 2.3599
    sharpness_l_c: 40.0
  - x_m: 6.7288
    y_m: 5.8498
    radius_m: 0.6467
    strength_c_c: 2.03
    sharpness_l_c: 40.0
  landmarks:
  - - 10.1859
    - 4.3754
  - - 6.8975
    - 3.8787
  - - 4.7097
    - 8.2758
  - - 7.5609
    - 2.9965
  - - 7.0659
    - 7.6473
  - - 5.5783
    - 5.2186
