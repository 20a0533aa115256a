# generated world standard-1-284 (rover_bringup.worlds)
scenario:
  name: standard-1-284
  seed: 1636695436
  start:
  - 1.3802
  - 0.2022
  - 2.189822
  goal:
  - 6.288
  - 4.9641
  duration_s: 530.3
  rough_regions:
  - x_m: 4.1114
    y_m: 2.8871
    radius_m: 0.4049
    strength_c_c: 2.4853
    sharpness_l_c: 40.0
  landmarks:
  - - 4.8585
    - 0.5429
  - - 6.1218
    - 1.6319
  - - 4.6815
    - 1.8127
  - - 7.2538
    - 2.6194
  - - 7.1088
    - 4.4658
  - - 7.5369
    - 4.7948
