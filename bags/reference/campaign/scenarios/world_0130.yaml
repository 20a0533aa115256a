# generated world standard-1-130 (rover_bringup.worlds)
scenario:
  name: standard-1-130
  seed: 1551925093
  start:
  - 8.0599
  - 0.7049
  - -1.786248
  goal:
  - 6.1943
  - -7.8197
  duration_s: 643.6
  rough_regions:
  - x_m: 7.5047
    y_m: -1.325
    radius_m: 0.7584
    strength_c_c: 2.3063
    sharpness_l_c: 40.0
  landmarks:
  - - 5.8733
    - -4.3876
  - - 9.5808
    - -1.8837
  - - 5.336
    - -1.8419
  - - 7.4163
    - 0.5855
  - - 5.111
    - -1.8129
  - - 9.5974
    - 0.0751
  - - 5.9002
    - -3.8717
  - - 6.7213
    - 1.9146
  - - 7.2755
    - 1.6534
