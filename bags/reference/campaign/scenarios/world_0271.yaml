# generated world hard-1-271 (rover_bringup.worlds)
scenario:
  name: hard-1-271
  seed: 2017982037
  start:
  - 7.1176
  - 1.1098
  - -1.362735
  goal:
  - 8.6392
  - -6.0978
  duration_s: 562.0
  rough_regions:
  - x_m: 7.4859
    y_m: -0.4734
    radius_m: 0.5524
    strength_c_c: 1.2604
    sharpness_l_c: 40.0
  - x_m: 7.9771
    y_m: -4.0846
    radius_m: 0.5105
    strength_c_c: 1.2511
    sharpness_l_c: 40.0
  landmarks:
  - - 9.8788
    - -0.5379
  - - 6.3855
    - -4.8556
  - - 7.8526
    - 1.9157
  - - 10.2144
    - -4.0273
  - - 9.1374
    - 1.8855
  - - 6.5356
    - -1.9569
  - - 8.6574
    - -1.0429
  - - 5.2146
    - -1.7997
  - - 6.2912
    - 0.6449
  - - 10.7155
    - -4.7183
  - - 6.195
    - 0.5706
  - - 5.8641
    - -0.78
