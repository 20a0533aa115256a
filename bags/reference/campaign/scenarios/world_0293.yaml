# generated world hard-1-293 (rover_bringup.worlds)
scenario:
  name: hard-1-293
  seed: 1270645470
  start:
  - 3.1351
  - 9.0476
  - -2.463151
  goal:
  - -1.5955
  - 5.2343
  duration_s: 484.6
  rough_regions:
  - x_m: 0.5859
    y_m: 6.5469
    radius_m: 0.8449
    strength_c_c: 1.6899
    sharpness_l_c: 40.0
  landmarks:
  - - 2.6314
    - 6.9269
  - - -2.7879
    - 7.2183
  - - -0.4669
    - 3.0896
  - - 1.7563
    - 5.641
