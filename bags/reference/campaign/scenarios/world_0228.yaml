# generated world standard-1-228 (rover_bringup.worlds)
scenario:
  name: standard-1-228
  seed: 580593453
  start:
  - 8.8637
  - 6.023
  - -0.032891
  goal:
  - 13.4201
  - -1.4579
  duration_s: 645.6
  rough_regions:
  - x_m: 11.6262
    y_m: 1.5308
    radius_m: 0.4063
    strength_c_c: 2.4289
    sharpness_l_c: 40.0
  - x_m: 10.4751
    y_m: 4.0065
    radius_m: 0.6718
    strength_c_c: 1.8858
    sharpness_l_c: 40.0
  landmarks:
  - - 10.5195
    - 5.9164
  - - 8.2609
    - 4.3281
  - - 12.7721
    - 2.2201
  - - 8.3337
    - 4.2262
