# generated world standard-1-56 (rover_bringup.worlds)
scenario:
  name: standard-1-56
  seed: 1942737743
  start:
  - 1.6723
  - 6.0578
  - -0.912079
  goal:
  - 9.7218
  - 9.812
  duration_s: 652.9
  rough_regions:
  - x_m: 8.6958
    y_m: 9.4367
    radius_m: 0.5259
    strength_c_c: 1.4421
    sharpness_l_c: 40.0
  landmarks:
  - - 5.7727
    - 9.5303
  - - 10.0566
    - 7.4861
  - - 8.9023
    - 7.5481
  - - 10.7764
    - 9.0747
  - - 6.4975
    - 6.7993
  - - 8.5309
    - 7.9269
  - - 4.9946
    - 6.7516
  - - 5.3646
    - 8.6982
  - - 1.7591
    - 4.235
