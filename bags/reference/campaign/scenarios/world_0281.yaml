# generated world hard-1-281 (rover_bringup.worlds)
scenario:
  name: hard-1-281
  seed: 1881760104
  start:
  - 8.2619
  - 2.2768
  - -0.235189
  goal:
  - 16.5931
  - -1.6264
  duration_s: 672.0
  rough_regions:
  - x_m: 13.0648
    y_m: 0.3561
    radius_m: 0.8464
    strength_c_c: 1.635
    sharpness_l_c: 40.0
  landmarks:
  - - 7.3682
    - 0.4139
  - - 7.805
    - 0.5708
  - - 13.4617
    - -1.715
  - - 16.8013
    - -3.3618
