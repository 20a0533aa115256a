# generated world standard-1-134 (rover_bringup.worlds)
scenario:
  name: standard-1-134
  seed: 31981015
  start:
  - 7.7229
  - 2.856
  - 2.672814
  goal:
  - -0.2329
  - 4.4692
  duration_s: 607.1
  rough_regions:
  - x_m: 5.3661
    y_m: 3.1483
    radius_m: 0.3649
    strength_c_c: 1.5233
    sharpness_l_c: 40.0
  - x_m: 2.6874
    y_m: 4.2308
    radius_m: 0.6374
    strength_c_c: 1.297
    sharpness_l_c: 40.0
  landmarks:
  - - 8.9153
    - 3.8029
  - - 0.929
    - 5.4861
  - - 0.2933
    - 5.3574
  - - 1.048
    - 2.7411
  - - 1.4542
    - 2.2701
  - - 2.0962
    - 1.9498
  - - 6.6823
    - 1.3135
  - - 5.3466
    - 4.9827
