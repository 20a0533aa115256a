# generated world standard-1-236 (rover_bringup.worlds)
scenario:
  name: standard-1-236
  seed: 1029782982
  start:
  - 1.9533
  - 2.045
  - 0.057617
  goal:
  - 1.6895
  - 8.0192
  duration_s: 478.8
  rough_regions:
  - x_m: 1.9665
    y_m: 4.3908
    radius_m: 0.446
    strength_c_c: 1.6279
    sharpness_l_c: 40.0
  landmarks:
  - - 4.194
    - 7.2498
  - - 3.7888
    - 5.665
  - - 0.8992
    - 1.5477
  - - 3.7895
    - 3.3178
  - - 0.2691
    - 8.8688
  - - 3.2077
    - 2.5113
  - - 4.1448
    - 6.016
  - - -0.7414
    - 8.3792
