# generated world hard-1-109 (rover_bringup.worlds)
scenario:
  name: hard-1-109
  seed: 1289762923
  start:
  - 4.4696
  - 6.7467
  - -0.545529
  goal:
  - 12.2732
  - 2.0102
  duration_s: 667.7
  rough_regions:
  - x_m: 7.2212
    y_m: 5.655
    radius_m: 0.9812
    strength_c_c: 1.8534
    sharpness_l_c: 40.0
  landmarks:
  - - 12.0608
    - 1.1889
  - - 12.4603
    - 3.029
  - - 4.2365
    - 5.2051
