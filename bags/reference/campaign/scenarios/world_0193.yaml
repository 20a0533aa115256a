# generated world hard-1-193 (rover_bringup.worlds)
scenario:
  name: hard-1-193
  seed: 272565018
  start:
  - 6.5277
  - 5.8771
  - -1.404987
  goal:
  - 7.3304
  - -1.5618
  duration_s: 568.9
  rough_regions:
  - x_m: 6.9134
    y_m: 1.7682
    radius_m: 0.3976
    strength_c_c: 2.2688
    sharpness_l_c: 40.0
  - x_m: 6.7142
    y_m: 3.0205
    radius_m: 0.3573
    strength_c_c: 1.3125
    sharpness_l_c: 40.0
  landmarks:
  - - 5.3875
    - 5.2515
  - - 7.9535
    - 3.6377
  - - 8.3771
    - 5.8949
