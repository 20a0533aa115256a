# generated world hard-1-17 (rover_bringup.worlds)
scenario:
  name: hard-1-17
  seed: 1222479401
  start:
  - 3.1887
  - 6.9879
  - -1.564099
  goal:
  - -4.249
  - 4.7229
  duration_s: 586.5
  rough_regions:
  - x_m: -2.0086
    y_m: 5.343
    radius_m: 0.8757
    strength_c_c: 2.4403
    sharpness_l_c: 40.0
  landmarks:
  - - 0.9834
    - 5.2529
  - - -3.0619
    - 7.0935
  - - 0.3373
    - 8.2015
