# generated world hard-1-229 (rover_bringup.worlds)
scenario:
  name: hard-1-229
  seed: 1618640569
  start:
  - 4.8719
  - 3.418
  - -0.954042
  goal:
  - -1.6798
  - -1.9708
  duration_s: 629.0
  rough_regions:
  - x_m: 2.8763
    y_m: 2.0262
    radius_m: 0.8196
    strength_c_c: 2.2296
    sharpness_l_c: 40.0
  landmarks:
  - - 4.4197
    - 4.4099
  - - 0.883
    - -1.6503
  - - 4.3467
    - 5.6112
