# generated world hard-1-283 (rover_bringup.worlds)
scenario:
  name: hard-1-283
  seed: 671971720
  start:
  - 7.9158
  - 1.1678
  - -0.152098
  goal:
  - 11.8348
  - -2.0248
  duration_s: 423.3
  rough_regions:
  - x_m: 9.0937
    y_m: 0.0052
    radius_m: 0.9441
    strength_c_c: 1.4314
    sharpness_l_c: 40.0
  landmarks:
  - - 9.3408
    - -2.0175
  - - 9.7841
    - -2.8156
  - - 7.0921
    - -0.1772
  - - 8.0497
    - -1.3836
  - - 11.1126
    - -2.2559
  - - 9.9535
    - 1.8053
  - - 7.4842
    - -0.5153
  - - 5.9825
    - -0.3043
  - - 8.7038
    - 3.4023
  - - 8.3858
    - -1.9094
