# generated world standard-1-10 (rover_bringup.worlds)
scenario:
  name: standard-1-10
  seed: 611938426
  start:
  - 1.8388
  - 3.3525
  - -0.868006
  goal:
  - 7.0624
  - -2.8142
  duration_s: 604.9
  rough_regions:
  - x_m: 5.9653
    y_m: -2.1828
    radius_m: 0.8125
    strength_c_c: 2.4011
    sharpness_l_c: 40.0
  - x_m: 4.8955
    y_m: -0.0304
    radius_m: 0.7472
    strength_c_c: 2.2491
    sharpness_l_c: 40.0
  landmarks:
  - - 6.5165
    - 0.3378
  - - 7.0186
    - 0.7635
  - - 4.9728
    - 2.1534
  - - 5.4892
    - 0.4064
  - - 5.9242
    - 1.431
  - - 1.777
    - 0.9372
