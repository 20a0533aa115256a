# generated world standard-1-144 (rover_bringup.worlds)
scenario:
  name: standard-1-144
  seed: 208598562
  start:
  - 3.5538
  - 0.2608
  - -0.512222
  goal:
  - 1.5176
  - -5.9297
  duration_s: 511.0
  rough_regions:
  - x_m: 2.6238
    y_m: -3.7191
    radius_m: 0.606
    strength_c_c: 2.0254
    sharpness_l_c: 40.0
  landmarks:
  - - 3.9183
    - -4.1291
  - - 1.1117
    - -1.7381
  - - 2.4939
    - -5.8629
