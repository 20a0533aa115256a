# generated world standard-1-24 (rover_bringup.worlds)
scenario:
  name: standard-1-24
  seed: 300533901
  start:
  - 1.3767
  - 4.9431
  - -1.802003
  goal:
  - 5.7117
  - 0.8815
  duration_s: 476.4
  rough_regions:
  - x_m: 4.8351
    y_m: 1.8943
    radius_m: 0.5313
    strength_c_c: 2.2557
    sharpness_l_c: 40.0
  landmarks:
  - - 2.9766
    - 0.1353
  - - 6.4264
    - 1.2135
  - - 1.3292
    - 3.17
