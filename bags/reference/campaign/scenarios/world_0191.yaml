# generated world hard-1-191 (rover_bringup.worlds)
scenario:
  name: hard-1-191
  seed: 564350997
  start:
  - 0.3755
  - 0.4632
  - 2.331122
  goal:
  - -6.441
  - 1.3915
  duration_s: 532.8
  rough_regions:
  - x_m: -2.6708
    y_m: 0.8696
    radius_m: 0.4227
    strength_c_c: 1.8348
    sharpness_l_c: 40.0
  landmarks:
  - - -1.9599
    - 2.3611
  - - -6.8539
    - -0.7844
  - - -5.5439
    - 2.868
  - - -6.3359
    - 3.0058
  - - -5.6386
    - -0.5594
  - - -1.2407
    - -1.0841
  - - -5.3817
    - 0.4114
  - - 1.0122
    - -1.7408
