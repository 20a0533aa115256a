# generated world standard-1-66 (rover_bringup.worlds)
scenario:
  name: standard-1-66
  seed: 16060219
  start:
  - 5.956
  - 6.2198
  - -1.616253
  goal:
  - 5.714
  - 0.8988
  duration_s: 439.6
  rough_regions:
  - x_m: 5.6597
    y_m: 2.2837
    radius_m: 0.6385
    strength_c_c: 1.4765
    sharpness_l_c: 40.0
  landmarks:
  - - 7.882
    - 5.6623
  - - 7.6643
    - 3.4861
  - - 4.5012
    - 5.6553
  - - 4.0118
    - 5.319
