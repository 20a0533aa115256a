# generated world hard-1-205 (rover_bringup.worlds)
scenario:
  name: hard-1-205
  seed: 279235721
  start:
  - 7.3886
  - 3.9766
  - 1.706854
  goal:
  - 12.6143
  - 6.8807
  duration_s: 478.7
  rough_regions:
  - x_m: 11.7729
    y_m: 6.2294
    radius_m: 0.3655
    strength_c_c: 1.2843
    sharpness_l_c: 40.0
  - x_m: 9.0852
    y_m: 5.2553
    radius_m: 0.5059
    strength_c_c: 1.6356
    sharpness_l_c: 40.0
  - x_m: 10.4056
    y_m: 5.5145
    radius_m: 0.3489
    strength_c_c: 1.6736
    sharpness_l_c: 40.0
  landmarks:
  - - 12.6617
    - 4.0495
  - - 7.711
    - 6.1699
  - - 11.9997
    - 9.0849
  - - 10.8113
    - 5.0004
