# generated world standard-1-218 (rover_bringup.worlds)
scenario:
  name: standard-1-218
  seed: 695802684
  start:
  - 9.8195
  - 2.2474
  - -0.747549
  goal:
  - 13.8337
  - 4.3995
  duration_s: 393.3
  rough_regions:
  - x_m: 12.8566
    y_m: 3.7534
    radius_m: 0.5454
    strength_c_c: 1.7308
    sharpness_l_c: 40.0
  landmarks:
  - - 12.8872
    - 2.8775
  - - 15.2654
    - 3.322
  - - 11.5595
    - 0.7748
  - - 13.2503
    - 2.6641
  - - 13.7955
    - 2.2998
