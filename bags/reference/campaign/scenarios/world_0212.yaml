# generated world standard-1-212 (rover_bringup.worlds)
scenario:
  name: standard-1-212
  seed: 1661089891
  start:
  - 5.1579
  - 5.0798
  - -0.378173
  goal:
  - 8.9183
  - 8.3639
  duration_s: 419.6
  rough_regions:
  - x_m: 7.8369
    y_m: 7.2598
    radius_m: 0.5018
    strength_c_c: 2.3928
    sharpness_l_c: 40.0
  - x_m: 6.2441
    y_m: 6.0793
    radius_m: 0.5904
    strength_c_c: 1.2323
    sharpness_l_c: 40.0
  landmarks:
  - - 4.1227
    - 5.7223
  - - 6.7316
    - 3.4333
  - - 6.3495
    - 8.732
  - - 5.9618
    - 3.6353
  - - 10.1439
    - 8.3532
  - - 10.5528
    - 7.0059
  - - 8.9108
    - 6.4867
