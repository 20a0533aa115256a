# generated world hard-1-177 (rover_bringup.worlds)
scenario:
  name: hard-1-177
  seed: 1730646858
  start:
  - 8.0453
  - 1.3088
  - -0.152625
  goal:
  - 8.0905
  - -3.0845
  duration_s: 383.6
  rough_regions:
  - x_m: 8.5437
    y_m: -1.0902
    radius_m: 0.7998
    strength_c_c: 2.1178
    sharpness_l_c: 40.0
  landmarks:
  - - 5.6405
    - 1.6216
  - - 6.0042
    - -0.3107
  - - 9.9209
    - -1.6497
  - - 6.3939
    - 1.1891
  - - 9.7407
    - -3.8795
  - - 10.3768
    - -1.0199
  - - 7.2878
    - -3.9105
  - - 9.0193
    - -2.2222
