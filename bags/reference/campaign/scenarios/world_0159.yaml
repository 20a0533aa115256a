# generated world hard-1-159 (rover_bringup.worlds)
scenario:
  name: hard-1-159
  seed: 1341713002
  start:
  - 6.7421
  - 7.5118
  - 0.49455
  goal:
  - 7.1765
  - 11.7477
  duration_s: 375.5
  rough_regions:
  - x_m: 7.3096
    y_m: 10.116
    radius_m: 0.7327
    strength_c_c: 1.669
    sharpness_l_c: 40.0
  landmarks:
  - - 5.8899
    - 11.7565
  - - 5.7573
    - 8.6868
  - - 9.5865
    - 12.2442
  - - 7.8032
    - 6.5133
  - - 6.4861
    - 11.5675
  - - 8.6461
    - 10.113
  - - 9.4268
    - 10.7744
  - - 8.7292
    - 7.5144
