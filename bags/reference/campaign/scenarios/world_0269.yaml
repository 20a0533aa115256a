# generated world hard-1-269 (rover_bringup.worlds)
scenario:
  name: hard-1-269
  seed: 1887600414
  start:
  - 8.8189
  - 1.7059
  - 2.831219
  goal:
  - 5.6573
  - 0.0568
  duration_s: 333.9
  rough_regions:
  - x_m: 7.6183
    y_m: 0.9865
    radius_m: 0.7398
    strength_c_c: 1.6879
    sharpness_l_c: 40.0
  landmarks:
  - - 8.8686
    - 2.769
  - - 6.6924
    - 2.8759
  - - 4.315
    - 0.7345
  - - 6.1648
    - -1.865
  - - 9.2873
    - -0.6478
  - - 8.7435
    - -0.7202
  - - 6.073
    - 1.758
  - - 4.2305
    - 0.729
  - - 6.4194
    - 2.5723
