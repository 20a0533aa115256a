# generated world hard-1-299 (rover_bringup.worlds)
scenario:
  name: hard-1-299
  seed: 620226482
  start:
  - 3.0182
  - 1.8482
  - -0.977477
  goal:
  - 5.7035
  - -2.1337
  duration_s: 408.2
  rough_regions:
  - x_m: 5.1003
    y_m: -0.9245
    radius_m: 0.4833
    strength_c_c: 2.2557
    sharpness_l_c: 40.0
  landmarks:
  - - 6.1229
    - -0.7629
  - - 3.5034
    - -3.2583
  - - 5.033
    - 0.5928
  - - 2.4457
    - -1.0627
  - - 4.6948
    - -2.4272
  - - 4.3692
    - -1.6045
  - - 2.0304
    - -0.3656
  - - 7.108
    - -0.615
  - - 3.2479
    - -1.4044
  - - 4.3114
    - -3.0167
