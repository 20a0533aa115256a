# generated world standard-1-70 (rover_bringup.worlds)
scenario:
  name: standard-1-70
  seed: 129715362
  start:
  - 7.4964
  - 8.6455
  - -0.970145
  goal:
  - 11.2291
  - 3.1972
  duration_s: 516.3
  rough_regions:
  - x_m: 9.3134
    y_m: 5.7404
    radius_m: 0.7757
    strength_c_c: 1.2098
    sharpness_l_c: 40.0
  landmarks:
  - - 9.9632
    - 8.0061
  - - 8.8587
    - 4.5424
  - - 10.0107
    - 9.1197
  - - 11.0734
    - 5.3913
  - - 7.0407
    - 6.3871
