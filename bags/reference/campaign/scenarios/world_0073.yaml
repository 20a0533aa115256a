# generated world hard-1-73 (rover_bringup.worlds)
scenario:
  name: hard-1-73
  seed: 1894223025
  start:
  - 4.6935
  - 0.4274
  - 0.338539
  goal:
  - 10.8061
  - 2.5796
  duration_s: 508.8
  rough_regions:
  - x_m: 9.4348
    y_m: 2.16
    radius_m: 0.8694
    strength_c_c: 1.9002
    sharpness_l_c: 40.0
  - x_m: 6.3072
    y_m: 0.8137
    radius_m: 0.5462
    strength_c_c: 2.141
    sharpness_l_c: 40.0
  landmarks:
  - - 3.4886
    - 0.8707
  - - 8.641
    - -0.804
  - - 8.3281
    - 0.2413
  - - 5.8826
    - -1.2482
  - - 11.644
    - 1.3851
  - - 6.9409
    - 0.1844
  - - 10.8011
    - 3.2424
  - - 3.5801
    - 2.3946
  - - 6.5367
    - 2.6467
  - - 10.4991
    - 4.9563
  - - 4.9321
    - 2.7068
