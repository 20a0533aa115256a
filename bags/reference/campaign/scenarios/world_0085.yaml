# generated world hard-1-85 (rover_bringup.worlds)
scenario:
  name: hard-1-85
  seed: 1860879450
  start:
  - 1.4091
  - 0.7881
  - 1.771649
  goal:
  - -0.6428
  - 7.6866
  duration_s: 551.8
  rough_regions:
  - x_m: 0.1546
    y_m: 4.2263
    radius_m: 0.625
    strength_c_c: 1.6492
    sharpness_l_c: 40.0
  - x_m: 0.1607
    y_m: 6.2307
    radius_m: 0.5964
    strength_c_c: 2.0553
    sharpness_l_c: 40.0
  landmarks:
  - - 2.5593
    - 2.8389
  - - 1.2735
    - 5.1442
  - - -0.7832
    - 1.3757
  - - -0.9058
    - 1.9516
