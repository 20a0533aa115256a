# generated world standard-1-168 (rover_bringup.worlds)
scenario:
  name: standard-1-168
  seed: 1171612809
  start:
  - 6.5779
  - 3.0475
  - 1.906405
  goal:
  - 0.6692
  - 9.1545
  duration_s: 629.9
  rough_regions:
  - x_m: 3.6903
    y_m: 6.4007
    radius_m: 0.8215
    strength_c_c: 1.9183
    sharpness_l_c: 40.0
  - x_m: 5.4497
    y_m: 4.5364
    radius_m: 0.7935
    strength_c_c: 1.8277
    sharpness_l_c: 40.0
  landmarks:
  - - 5.4376
    - 2.0247
  - - 6.1397
    - 1.7796
  - - 3.0295
    - 9.9228
  - - 4.3468
    - 8.1613
  - - 3.2403
    - 9.7018
  - - 4.8443
    - 6.3154
