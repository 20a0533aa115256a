# generated world hard-1-79 (rover_bringup.worlds)
scenario:
  name: hard-1-79
  seed: 2089097076
  start:
  - 8.4375
  - 9.7424
  - -1.449503
  goal:
  - 5.1828
  - 9.2984
  duration_s: 317.1
  rough_regions:
  - x_m: 6.475
    y_m: 9.5876
    radius_m: 0.5827
    strength_c_c: 1.2891
    sharpness_l_c: 40.0
  landmarks:
  - - 7.7911
    - 7.2875
  - - 7.9265
    - 8.322
  - - 7.4203
    - 11.5453
  - - 5.0876
    - 6.8828
  - - 7.2524
    - 8.4994
  - - 4.5214
    - 10.513
  - - 6.9908
    - 11.1948
  - - 5.0038
    - 11.4224
  - - 5.4479
    - 11.3129
  - - 5.3137
    - 7.3912
