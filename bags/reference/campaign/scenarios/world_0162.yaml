# generated world standard-1-162 (rover_bringup.worlds)
scenario:
  name: standard-1-162
  seed: 1058864725
  start:
  - 2.0634
  - 1.4918
  - 1.676523
  goal:
  - 1.025
  - 6.2946
  duration_s: 414.8
  rough_regions:
  - x_m: 1.2658
    y_m: 5.193
    radius_m: 0.4442
    strength_c_c: 1.4634
    sharpness_l_c: 40.0
  landmarks:
  - - -0.8411
    - 4.4441
  - - 2.7655
    - 5.6417
  - - 3.4046
    - 2.4487
  - - -1.0301
    - 4.2262
  - - 0.1194
    - 4.7598
  - - 0.1494
    - 6.0932
