# generated world hard-1-173 (rover_bringup.worlds)
scenario:
  name: hard-1-173
  seed: 1674276330
  start:
  - 2.8116
  - 4.827
  - -2.355537
  goal:
  - 2.1526
  - 1.5294
  duration_s: 321.8
  rough_regions:
  - x_m: 2.7994
    y_m: 2.948
    radius_m: 0.7096
    strength_c_c: 1.8032
    sharpness_l_c: 40.0
  landmarks:
  - - 3.7474
    - 4.1973
  - - 4.217
    - 0.2036
  - - 3.7371
    - 1.8342
  - - 4.0601
    - 1.033
  - - 3.1274
    - 0.7966
  - - 1.1464
    - 3.7725
  - - 0.3395
    - 1.2632
  - - 4.4747
    - 3.2311
  - - 1.4187
    - 6.0224
