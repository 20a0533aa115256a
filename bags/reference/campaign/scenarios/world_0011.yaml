# generated world hard-1-11 (rover_bringup.worlds)
scenario:
  name: hard-1-11
  seed: 796956095
  start:
  - 5.0022
  - 7.1205
  - 0.87585
  goal:
  - 7.1001
  - 9.7928
  duration_s: 323.8
  rough_regions:
  - x_m: 5.6523
    y_m: 8.1727
    radius_m: 0.738
    strength_c_c: 1.7308
    sharpness_l_c: 40.0
  landmarks:
  - - 3.6945
    - 7.9992
  - - 6.6878
    - 7.3774
  - - 4.4529
    - 7.6817
  - - 7.7524
    - 9.5721
  - - 6.3692
    - 10.2147
  - - 6.0553
    - 11.246
  - - 4.2422
    - 7.8761
  - - 4.8923
    - 10.6364
  - - 8.4341
    - 8.2221
