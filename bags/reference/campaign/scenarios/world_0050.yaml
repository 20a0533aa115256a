# generated world standard-1-50 (rover_bringup.worlds)
scenario:
  name: standard-1-50
  seed: 2092397822
  start:
  - 6.5094
  - 9.7048
  - -3.071299
  goal:
  - 2.4767
  - 7.1371
  duration_s: 406.8
  rough_regions:
  - x_m: 4.7096
    y_m: 8.5859
    radius_m: 0.8865
    strength_c_c: 1.5377
    sharpness_l_c: 40.0
  landmarks:
  - - 4.0182
    - 9.2246
  - - 6.262
    - 10.978
  - - 1.2212
    - 8.221
  - - 3.007
    - 6.5638
