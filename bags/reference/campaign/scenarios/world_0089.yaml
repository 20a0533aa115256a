# generated world hard-1-89 (rover_bringup.worlds)
scenario:
  name: hard-1-89
  seed: 1845523229
  start:
  - 2.712
  - 5.8467
  - 0.87382
  goal:
  - 7.8443
  - 11.9775
  duration_s: 599.7
  rough_regions:
  - x_m: 6.951
    y_m: 10.832
    radius_m: 0.6036
    strength_c_c: 1.2865
    sharpness_l_c: 40.0
  - x_m: 4.118
    y_m: 7.483
    radius_m: 0.6444
    strength_c_c: 1.9642
    sharpness_l_c: 40.0
  landmarks:
  - - 3.8344
    - 3.9163
  - - 7.6342
    - 9.6046
  - - 7.223
    - 13.0069
  - - 5.7078
    - 7.2219
  - - 5.3002
    - 12.6315
  - - 7.0764
    - 9.4703
  - - 1.7736
    - 6.5325
  - - 4.813
    - 9.5165
  - - 8.9724
    - 9.6929
  - - 4.6269
    - 4.8032
  - - 4.0706
    - 9.7668
  - - 2.9434
    - 7.5626
