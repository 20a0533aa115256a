# generated world standard-1-68 (rover_bringup.worlds)
scenario:
  name: standard-1-68
  seed: 1892422807
  start:
  - 0.9525
  - 3.0599
  - -2.768338
  goal:
  - 0.4357
  - -2.724
  duration_s: 468.4
  rough_regions:
  - x_m: 0.4025
    y_m: -1.4691
    radius_m: 0.7823
    strength_c_c: 1.3459
    sharpness_l_c: 40.0
  landmarks:
  - - 2.1644
    - 0.1252
  - - 2.7194
    - 2.2584
  - - -1.7222
    - -0.1984
  - - 3.3325
    - 3.5464
  - - -1.8347
    - -1.7843
  - - 2.7926
    - -0.9411
