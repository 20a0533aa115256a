# generated world standard-1-102 (rover_bringup.worlds)
scenario:
  name: standard-1-102
  seed: 112960928
  start:
  - 7.2745
  - 0.792
  - 0.923011
  goal:
  - 8.0522
  - 5.2837
  duration_s: 393.5
  rough_regions:
  - x_m: 8.1567
    y_m: 4.1397
    radius_m: 0.5992
    strength_c_c: 2.4051
    sharpness_l_c: 40.0
  landmarks:
  - - 5.9637
    - 3.9486
  - - 8.9264
    - 5.4413
  - - 8.3025
    - 0.5878
  - - 9.6792
    - 1.6837
  - - 8.0675
    - 0.0471
