# generated world hard-1-45 (rover_bringup.worlds)
scenario:
  name: hard-1-45
  seed: 288697847
  start:
  - 1.9353
  - 4.6968
  - 0.522819
  goal:
  - -0.0993
  - 11.2777
  duration_s: 533.3
  rough_regions:
  - x_m: -0.0662
    y_m: 9.9821
    radius_m: 0.6662
    strength_c_c: 2.0301
    sharpness_l_c: 40.0
  - x_m: 1.0244
    y_m: 8.4687
    radius_m: 0.4694
    strength_c_c: 2.0265
    sharpness_l_c: 40.0
  landmarks:
  - - -0.4
    - 10.2111
  - - 2.7574
    - 10.0096
  - - 1.8105
    - 8.0489
