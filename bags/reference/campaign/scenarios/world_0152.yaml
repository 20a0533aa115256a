# generated world standard-1-152 (rover_bringup.worlds)
scenario:
  name: standard-1-152
  seed: 236315367
  start:
  - 4.6412
  - 1.5908
  - -2.431398
  goal:
  - 0.0818
  - -2.3298
  duration_s: 480.8
  rough_regions:
  - x_m: 3.305
    y_m: 0.2768
    radius_m: 0.5838
    strength_c_c: 1.9845
    sharpness_l_c: 40.0
  - x_m: 0.6481
    y_m: -1.4144
    radius_m: 0.7435
    strength_c_c: 2.4026
    sharpness_l_c: 40.0
  landmarks:
  - - 2.5813
    - 1.5498
  - - 3.0106
    - 3.0592
  - - 5.0891
    - -0.152
  - - 1.3757
    - 1.7089
  - - 3.5031
    - -0.9152
  - - 4.4538
    - 0.2373
  - - 4.7902
    - -0.1191
  - - 0.079
    - -0.3811
