# generated world hard-1-199 (rover_bringup.worlds)
scenario:
  name: hard-1-199
  seed: 54103084
  start:
  - 1.6864
  - 2.1813
  - 0.314182
  goal:
  - 2.2959
  - 6.3599
  duration_s: 373.4
  rough_regions:
  - x_m: 2.3031
    y_m: 5.058
    radius_m: 0.3689
    strength_c_c: 1.3787
    sharpness_l_c: 40.0
  landmarks:
  - - 4.1919
    - 4.3101
  - - 0.6602
    - 3.7111
  - - 3.8593
    - 2.6848
  - - 3.8969
    - 4.1683
