# generated world standard-1-106 (rover_bringup.worlds)
scenario:
  name: standard-1-106
  seed: 1934758316
  start:
  - 8.1409
  - 7.6363
  - -1.529332
  goal:
  - 8.369
  - 2.1369
  duration_s: 450.2
  rough_regions:
  - x_m: 8.3203
    y_m: 4.607
    radius_m: 0.3155
    strength_c_c: 2.049
    sharpness_l_c: 40.0
  landmarks:
  - - 9.3697
    - 1.7996
  - - 9.8239
    - 5.5028
  - - 9.8127
    - 3.838
