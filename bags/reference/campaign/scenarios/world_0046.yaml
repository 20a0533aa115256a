# generated world standard-1-46 (rover_bringup.worlds)
scenario:
  name: standard-1-46
  seed: 2098498326
  start:
  - 4.3503
  - 3.3774
  - -1.261753
  goal:
  - 2.0786
  - -2.0609
  duration_s: 473.6
  rough_regions:
  - x_m: 2.5221
    y_m: -0.5622
    radius_m: 0.7993
    strength_c_c: 2.0203
    sharpness_l_c: 40.0
  landmarks:
  - - 0.916
    - -0.8605
  - - 1.9472
    - 1.0754
  - - 1.9561
    - 0.654
  - - 5.8677
    - 3.367
