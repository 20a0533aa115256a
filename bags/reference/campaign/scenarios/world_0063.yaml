# generated world hard-1-63 (rover_bringup.worlds)
scenario:
  name: hard-1-63
  seed: 1036155850
  start:
  - 9.9274
  - 5.6045
  - -1.094549
  goal:
  - 5.9597
  - -2.0227
  duration_s: 635.8
  rough_regions:
  - x_m: 6.7025
    y_m: -0.6821
    radius_m: 0.6331
    strength_c_c: 1.3767
    sharpness_l_c: 40.0
  landmarks:
  - - 7.545
    - 3.6547
  - - 6.7816
    - 1.3887
  - - 5.8441
    - -0.1054
  - - 6.5923
    - 4.0761
  - - 5.3811
    - -0.5987
  - - 8.2135
    - -0.6061
  - - 7.9726
    - 6.3528
  - - 9.5856
    - 3.0045
  - - 5.1856
    - -0.6627
  - - 9.3192
    - 2.2515
