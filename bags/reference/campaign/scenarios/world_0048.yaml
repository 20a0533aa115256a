# generated world standard-1-48 (rover_bringup.worlds)
scenario:
  name: standard-1-48
  seed: 2059160849
  start:
  - 0.5124
  - 7.9052
  - 3.014724
  goal:
  - -4.9666
  - 6.1949
  duration_s: 464.4
  rough_regions:
  - x_m: -3.4268
    y_m: 6.9315
    radius_m: 0.4886
    strength_c_c: 2.3364
    sharpness_l_c: 40.0
  - x_m: -0.9344
    y_m: 7.2615
    radius_m: 0.5001
    strength_c_c: 2.1318
    sharpness_l_c: 40.0
  landmarks:
  - - -0.0934
    - 5.1559
  - - -2.5852
    - 5.2669
  - - -4.1305
    - 8.3078
  - - -4.4277
    - 7.4655
  - - -4.6028
    - 4.727
  - - -6.1461
    - 7.4502
  - - -3.306
    - 9.1301
