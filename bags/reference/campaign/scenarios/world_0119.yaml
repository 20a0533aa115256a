# generated world hard-1-119 (rover_bringup.worlds)
scenario:
  name: hard-1-119
  seed: 373424182
  start:
  - 5.2365
  - 8.1321
  - -1.627168
  goal:
  - 0.9323
  - 1.7565
  duration_s: 581.6
  rough_regions:
  - x_m: 2.7138
    y_m: 4.7703
    radius_m: 0.3819
    strength_c_c: 1.7093
    sharpness_l_c: 40.0
  landmarks:
  - - 3.4315
    - 8.0424
  - - 3.4602
    - 8.8288
  - - 1.8472
    - 0.2519
  - - 0.6621
    - 4.7624
  - - 3.712
    - 3.2542
  - - 4.4063
    - 4.9573
  - - 5.3411
    - 5.5107
  - - 4.7313
    - 4.9664
  - - 2.9321
    - 7.0103
  - - 1.1875
    - 0.6827
  - - 5.7485
    - 6.9723
