# generated world standard-1-100 (rover_bringup.worlds)
scenario:
  name: standard-1-100
  seed: 609607885
  start:
  - 1.937
  - 1.1394
  - -2.959549
  goal:
  - -6.3643
  - -0.3888
  duration_s: 626.4
  rough_regions:
  - x_m: -5.13
    y_m: -0.263
    radius_m: 0.5403
    strength_c_c: 1.2402
    sharpness_l_c: 40.0
  landmarks:
  - - -5.8817
    - 1.4563
  - - -5.2764
    - 0.7025
  - - -6.4395
    - -1.2916
