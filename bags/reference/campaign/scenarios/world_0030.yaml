# generated world standard-1-30 (rover_bringup.worlds)
scenario:
  name: standard-1-30
  seed: 927964107
  start:
  - 0.8817
  - 1.4145
  - -2.772812
  goal:
  - 3.3186
  - -6.0803
  duration_s: 592.9
  rough_regions:
  - x_m: 1.2007
    y_m: -0.2135
    radius_m: 0.3823
    strength_c_c: 2.3554
    sharpness_l_c: 40.0
  landmarks:
  - - 4.3528
    - -1.5095
  - - 1.0919
    - -2.0468
  - - 3.8294
    - -3.0974
  - - 1.2831
    - -6.8254
  - - 2.6321
    - -7.2981
