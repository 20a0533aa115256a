# generated world standard-1-270 (rover_bringup.worlds)
scenario:
  name: standard-1-270
  seed: 1706620157
  start:
  - 3.9574
  - 0.1057
  - 1.324571
  goal:
  - 9.6658
  - -0.924
  duration_s: 468.0
  rough_regions:
  - x_m: 8.4699
    y_m: -0.5582
    radius_m: 0.3259
    strength_c_c: 1.3916
    sharpness_l_c: 40.0
  landmarks:
  - - 5.7363
    - -1.056
  - - 10.6434
    - 0.275
  - - 4.7421
    - 2.0772
