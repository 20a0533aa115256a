# generated world standard-1-140 (rover_bringup.worlds)
scenario:
  name: standard-1-140
  seed: 727859463
  start:
  - 4.7724
  - 9.4122
  - -3.01522
  goal:
  - -1.969
  - 8.5557
  duration_s: 527.7
  rough_regions:
  - x_m: 2.3592
    y_m: 9.3938
    radius_m: 0.5481
    strength_c_c: 1.6156
    sharpness_l_c: 40.0
  landmarks:
  - - 1.6247
    - 10.5926
  - - -1.1642
    - 7.1243
  - - 2.6061
    - 10.4437
  - - 5.666
    - 7.2552
  - - 2.917
    - 10.5582
