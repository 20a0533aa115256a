# generated world standard-1-90 (rover_bringup.worlds)
scenario:
  name: standard-1-90
  seed: 1786784016
  start:
  - 1.1957
  - 7.2558
  - 1.078944
  goal:
  - -2.2542
  - 10.4375
  duration_s: 401.6
  rough_regions:
  - x_m: -1.4784
    y_m: 9.1078
    radius_m: 0.7642
    strength_c_c: 1.2907
    sharpness_l_c: 40.0
  landmarks:
  - - -0.4866
    - 5.9382
  - - -1.331
    - 6.3886
  - - 1.1369
    - 8.3325
  - - -3.8031
    - 9.4248
  - - -1.4898
    - 8.5816
  - - -0.5005
    - 11.5581
  - - -0.9174
    - 8.256
  - - 0.6335
    - 10.3075
