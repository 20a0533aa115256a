# generated world standard-1-178 (rover_bringup.worlds)
scenario:
  name: standard-1-178
  seed: 1290823256
  start:
  - 0.5551
  - 3.3286
  - -0.036716
  goal:
  - 6.3815
  - 3.1146
  duration_s: 469.8
  rough_regions:
  - x_m: 2.2308
    y_m: 3.121
    radius_m: 0.3093
    strength_c_c: 1.6984
    sharpness_l_c: 40.0
  - x_m: 4.1714
    y_m: 3.0883
    radius_m: 0.703
    strength_c_c: 1.7233
    sharpness_l_c: 40.0
  landmarks:
  - - 3.3901
    - 0.8658
  - - 4.0685
    - 0.907
  - - 4.1286
    - 1.4856
