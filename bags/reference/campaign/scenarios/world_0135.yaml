# generated world hard-1-135 (rover_bringup.worlds)
scenario:
  name: hard-1-135
  seed: 598795637
  start:
  - 5.9911
  - 5.8941
  - -2.089827
  goal:
  - -0.4212
  - 6.334
  duration_s: 505.6
  rough_regions:
  - x_m: 2.1112
    y_m: 6.2602
    radius_m: 0.3549
    strength_c_c: 1.8259
    sharpness_l_c: 40.0
  landmarks:
  - - 5.3633
    - 4.7847
  - - -1.2397
    - 7.3895
  - - 3.3838
    - 4.1007
  - - 7.0124
    - 8.2755
  - - 3.3239
    - 4.3998
