# generated world hard-1-93 (rover_bringup.worlds)
scenario:
  name: hard-1-93
  seed: 1075994092
  start:
  - 8.9104
  - 1.1633
  - -1.806685
  goal:
  - 7.8579
  - -3.2153
  duration_s: 390.2
  rough_regions:
  - x_m: 8.1686
    y_m: -1.7387
    radius_m: 0.5446
    strength_c_c: 1.4835
    sharpness_l_c: 40.0
  - x_m: 8.3167
    y_m: -0.0237
    radius_m: 0.8037
    strength_c_c: 1.5212
    sharpness_l_c: 40.0
  landmarks:
  - - 6.8415
    - 0.0196
  - - 7.8092
    - 1.0639
  - - 7.3674
    - 0.4363
  - - 5.6084
    - -2.0063
  - - 9.4964
    - -4.3464
  - - 10.9543
    - 0.1763
  - - 6.9737
    - 1.213
