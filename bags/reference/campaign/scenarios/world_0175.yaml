# generated world hard-1-175 (rover_bringup.worlds)
scenario:
  name: hard-1-175
  seed: 367845797
  start:
  - 0.9194
  - 9.621
  - 0.435237
  goal:
  - -0.4001
  - 13.338
  duration_s: 356.7
  rough_regions:
  - x_m: 0.1144
    y_m: 12.4034
    radius_m: 0.4443
    strength_c_c: 2.2101
    sharpness_l_c: 40.0
  landmarks:
  - - -2.5615
    - 12.928
  - - 2.387
    - 11.1987
  - - -2.1934
    - 11.2263
  - - 1.9745
    - 10.3907
  - - -2.4246
    - 11.7766
  - - 2.3078
    - 9.3655
  - - -1.0372
    - 9.4269
  - - -0.2044
    - 8.4415
  - - -1.5949
    - 10.2326
