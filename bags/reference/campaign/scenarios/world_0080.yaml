# generated world standard-1-80 (rover_bringup.worlds)
scenario:
  name: standard-1-80
  seed: 1956613379
  start:
  - 2.3949
  - 3.9554
  - 2.835266
  goal:
  - -3.1822
  - 4.5163
  duration_s: 456.3
  rough_regions:
  - x_m: -0.4589
    y_m: 4.1959
    radius_m: 0.502
    strength_c_c: 1.8069
    sharpness_l_c: 40.0
  landmarks:
  - - -0.0056
    - 3.3768
  - - 3.4462
    - 5.8298
  - - -0.4275
    - 2.1875
  - - -3.8473
    - 3.4816
  - - -1.9599
    - 5.0037
  - - -2.7468
    - 6.056
