# generated world hard-1-123 (rover_bringup.worlds)
scenario:
  name: hard-1-123
  seed: 526912208
  start:
  - 7.2498
  - 3.4947
  - -1.852698
  goal:
  - 12.4789
  - 0.7174
  duration_s: 475.3
  rough_regions:
  - x_m: 9.6778
    y_m: 2.5254
    radius_m: 0.8614
    strength_c_c: 1.856
    sharpness_l_c: 40.0
  - x_m: 11.3997
    y_m: 1.4729
    radius_m: 0.43
    strength_c_c: 2.2963
    sharpness_l_c: 40.0
  landmarks:
  - - 12.1938
    - 3.1225
  - - 7.1397
    - 1.5035
  - - 9.4999
    - 0.7135
  - - 7.6787
    - 4.3804
  - - 8.7808
    - 4.0761
  - - 11.2101
    - -0.9827
  - - 11.9032
    - 3.0326
  - - 10.0937
    - 3.8462
  - - 10.525
    - 0.9321
