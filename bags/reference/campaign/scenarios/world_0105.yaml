# generated world hard-1-105 (rover_bringup.worlds)
scenario:
  name: hard-1-105
  seed: 510013678
  start:
  - 8.0175
  - 0.7318
  - 2.372033
  goal:
  - 1.948
  - -3.0792
  duration_s: 550.0
  rough_regions:
  - x_m: 3.2697
    y_m: -2.058
    radius_m: 0.5794
    strength_c_c: 1.614
    sharpness_l_c: 40.0
  - x_m: 5.3001
    y_m: -0.7275
    radius_m: 0.8113
    strength_c_c: 2.4785
    sharpness_l_c: 40.0
  landmarks:
  - - 7.1755
    - -2.7177
  - - 7.1789
    - -2.3679
  - - 2.5944
    - -1.9487
  - - 4.7581
    - -2.9871
  - - 5.9129
    - -1.6846
  - - 4.8551
    - -3.9745
  - - 7.6761
    - 2.1903
  - - 1.6359
    - -1.7285
  - - 8.8184
    - 0.1119
