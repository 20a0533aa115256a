# generated world standard-1-8 (rover_bringup.worlds)
scenario:
  name: standard-1-8
  seed: 423170272
  start:
  - 9.344
  - 6.7873
  - -0.21925
  goal:
  - 14.1414
  - 1.797
  duration_s: 535.3
  rough_regions:
  - x_m: 13.198
    y_m: 3.1222
    radius_m: 0.8546
    strength_c_c: 1.3165
    sharpness_l_c: 40.0
  landmarks:
  - - 12.1986
    - 1.9838
  - - 11.6246
    - 1.8262
  - - 14.9755
    - 2.2777
  - - 12.3113
    - 1.2609
  - - 14.7047
    - 4.6202
  - - 13.4861
    - 5.0819
  - - 12.2292
    - 7.3498
  - - 9.5443
    - 4.4168
