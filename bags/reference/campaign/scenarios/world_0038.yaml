# generated world standard-1-38 (rover_bringup.worlds)
scenario:
  name: standard-1-38
  seed: 1796803609
  start:
  - 5.0847
  - 6.479
  - 2.90952
  goal:
  - -0.8181
  - 7.5522
  duration_s: 480.0
  rough_regions:
  - x_m: 0.7571
    y_m: 7.4042
    radius_m: 0.6749
    strength_c_c: 2.3369
    sharpness_l_c: 40.0
  landmarks:
  - - 2.9897
    - 5.9991
  - - 1.7712
    - 4.8954
  - - 3.6999
    - 4.978
  - - 3.4264
    - 6.1218
  - - 6.0018
    - 8.0007
  - - 5.1338
    - 7.2471
  - - 2.9608
    - 5.4928
  - - -1.3962
    - 6.369
  - - 2.9555
    - 4.6058
