# generated world standard-1-196 (rover_bringup.worlds)
scenario:
  name: standard-1-196
  seed: 1348745380
  start:
  - 6.7276
  - 8.664
  - -1.364952
  goal:
  - 8.238
  - 1.4305
  duration_s: 563.4
  rough_regions:
  - x_m: 7.791
    y_m: 2.7862
    radius_m: 0.8359
    strength_c_c: 2.1893
    sharpness_l_c: 40.0
  - x_m: 6.9514
    y_m: 6.1443
    radius_m: 0.8345
    strength_c_c: 1.8552
    sharpness_l_c: 40.0
  landmarks:
  - - 10.0781
    - 1.3246
  - - 5.6993
    - 4.6687
  - - 10.4947
    - 1.3764
  - - 8.5846
    - 9.3034
  - - 7.329
    - 9.1593
  - - 7.7817
    - 9.7756
  - - 8.7832
    - 9.2323
  - - 6.1792
    - 0.3143
