# generated world standard-1-26 (rover_bringup.worlds)
scenario:
  name: standard-1-26
  seed: 418014063
  start:
  - 3.4368
  - 9.2587
  - -0.425975
  goal:
  - 1.2667
  - 4.2269
  duration_s: 448.8
  rough_regions:
  - x_m: 2.3913
    y_m: 7.3247
    radius_m: 0.3692
    strength_c_c: 2.2585
    sharpness_l_c: 40.0
  - x_m: 1.9038
    y_m: 5.9215
    radius_m: 0.3065
    strength_c_c: 1.6866
    sharpness_l_c: 40.0
  landmarks:
  - - 0.6468
    - 8.9401
  - - 0.282
    - 7.317
  - - 4.0615
    - 7.3485
  - - 0.7722
    - 9.0254
  - - 5.5304
    - 7.8785
  - - 2.3321
    - 8.3822
  - - 2.5129
    - 10.2343
