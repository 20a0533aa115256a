# generated world hard-1-137 (rover_bringup.worlds)
scenario:
  name: hard-1-137
  seed: 1529122140
  start:
  - 2.0138
  - 0.1088
  - 2.786751
  goal:
  - -0.3227
  - 4.8876
  duration_s: 439.2
  rough_regions:
  - x_m: 1.4299
    y_m: 2.2621
    radius_m: 0.8092
    strength_c_c: 1.9651
    sharpness_l_c: 40.0
  landmarks:
  - - 2.2812
    - 4.2006
  - - -1.6745
    - 3.0964
  - - 0.3446
    - 5.1246
  - - -0.5084
    - 2.1386
  - - -0.2359
    - 1.9951
  - - 0.3034
    - -0.362
  - - -2.5293
    - 4.7555
  - - 2.8884
    - 1.249
  - - 1.734
    - -0.7551
  - - -0.4288
    - 1.992
  - - 1.4491
    - 3.7786
