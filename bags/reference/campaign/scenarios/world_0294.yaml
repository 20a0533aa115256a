# generated world standard-1-294 (rover_bringup.worlds)
scenario:
  name: standard-1-294
  seed: 407887011
  start:
  - 6.0723
  - 6.4123
  - -0.251691
  goal:
  - 4.9553
  - -0.8084
  duration_s: 558.4
  rough_regions:
  - x_m: 5.1678
    y_m: 0.475
    radius_m: 0.67
    strength_c_c: 1.536
    sharpness_l_c: 40.0
  - x_m: 5.3491
    y_m: 3.5596
    radius_m: 0.4896
    strength_c_c: 1.6856
    sharpness_l_c: 40.0
  landmarks:
  - - 4.5088
    - 6.0693
  - - 3.8916
    - 7.2964
  - - 3.5392
    - -0.8172
  - - 3.1972
    - 1.0788
  - - 6.7602
    - 0.8994
  - - 3.7482
    - 0.8759
  - - 3.8025
    - 3.0504
  - - 4.9974
    - 6.727
