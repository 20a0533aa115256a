# A harder scenario of ours: two rough discs on the route, a different seed. Same rover.
scenario:
  name: two_regions
  seed: 7
  start: [1.0, 3.0, 0.0]
  goal: [7.0, 4.0]
  duration_s: 500.0
  rough_regions:
    - {x_m: 2.15, y_m: 3.1917, radius_m: 0.5, strength_c_c: 1.5, sharpness_l_c: 40.0}
    - {x_m: 4.6, y_m: 3.5, radius_m: 0.6, strength_c_c: 2.0, sharpness_l_c: 40.0}
  landmarks:
    - [1.6, 1.9]
    - [2.6, 4.6]
    - [3.6, 2.3]
    - [4.4, 5.0]
    - [5.4, 2.7]
    - [6.2, 5.3]
    - [7.6, 3.0]
    - [8.0, 4.8]
