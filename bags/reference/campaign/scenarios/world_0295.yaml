# generated world hard-1-295 (rover_bringup.worlds)
scenario:
  name: hard-1-295
  seed: 220249310
  start:
  - 5.6071
  - 9.3434
  - 2.629337
  goal:
  - -0.7397
  - 12.9124
  duration_s: 556.9
  rough_regions:
  - x_m: 3.9572
    y_m: 10.4961
    radius_m: 0.9533
    strength_c_c: 1.2916
    sharpness_l_c: 40.0
  - x_m: 1.7579
    y_m: 11.5405
    radius_m: 0.7661
    strength_c_c: 1.5386
    sharpness_l_c: 40.0
  landmarks:
  - - 4.7161
    - 12.6302
  - - 2.2587
    - 8.5616
  - - -0.8459
    - 11.4767
  - - 1.1303
    - 10.9787
  - - -0.6831
    - 14.3709
  - - 3.373
    - 9.4593
  - - 4.4281
    - 11.1895
