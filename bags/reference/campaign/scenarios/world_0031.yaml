# generated world hard-1-31 (rover_bringup.worlds)
scenario:
  name: hard-1-31
  seed: 758981896
  start:
  - 3.3739
  - 5.6166
  - 2.84362
  goal:
  - -1.8099
  - 2.7664
  duration_s: 474.9
  rough_regions:
  - x_m: 0.4768
    y_m: 4.1094
    radius_m: 0.7564
    strength_c_c: 1.426
    sharpness_l_c: 40.0
  landmarks:
  - - -0.6203
    - 2.7128
  - - 3.4625
    - 3.1052
  - - -1.8127
    - 5.305
