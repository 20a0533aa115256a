# generated world standard-1-266 (rover_bringup.worlds)
scenario:
  name: standard-1-266
  seed: 405474934
  start:
  - 0.1925
  - 4.3928
  - -1.825971
  goal:
  - 7.0881
  - 1.1009
  duration_s: 578.5
  rough_regions:
  - x_m: 5.7559
    y_m: 1.5468
    radius_m: 0.7364
    strength_c_c: 1.5296
    sharpness_l_c: 40.0
  landmarks:
  - - 4.5778
    - 4.6003
  - - 1.8166
    - 5.4906
  - - 6.75
    - 2.4396
  - - 5.9597
    - 4.2081
  - - 2.3031
    - 2.163
