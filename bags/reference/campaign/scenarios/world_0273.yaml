# generated world hard-1-273 (rover_bringup.worlds)
scenario:
  name: hard-1-273
  seed: 605727531
  start:
  - 1.7736
  - 4.209
  - 2.484954
  goal:
  - -6.7285
  - 3.7235
  duration_s: 631.0
  rough_regions:
  - x_m: -2.7192
    y_m: 3.9821
    radius_m: 0.6725
    strength_c_c: 2.2687
    sharpness_l_c: 40.0
  - x_m: -5.244
    y_m: 3.6564
    radius_m: 0.4255
    strength_c_c: 1.8576
    sharpness_l_c: 40.0
  landmarks:
  - - -0.7006
    - 3.2027
  - - -5.0711
    - 4.8077
  - - -2.8501
    - 6.4459
  - - -4.4014
    - 5.5033
  - - -6.8585
    - 5.9874
  - - -7.398
    - 4.3566
  - - -3.0697
    - 2.2136
  - - 1.2361
    - 2.6333
  - - -6.425
    - 2.0312
  - - 2.2448
    - 6.0352
