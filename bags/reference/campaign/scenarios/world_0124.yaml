# generated world standard-1-124 (rover_bringup.worlds)
scenario:
  name: standard-1-124
  seed: 1585135994
  start:
  - 4.418
  - 5.4938
  - -1.967299
  goal:
  - 1.7488
  - -0.8816
  duration_s: 534.7
  rough_regions:
  - x_m: 3.9126
    y_m: 3.7715
    radius_m: 0.6042
    strength_c_c: 1.5764
    sharpness_l_c: 40.0
  - x_m: 3.2346
    y_m: 1.9089
    radius_m: 0.5752
    strength_c_c: 1.3883
    sharpness_l_c: 40.0
  landmarks:
  - - 4.0783
    - 2.006
  - - 5.6889
    - 5.8021
  - - 2.4494
    - 6.2537
  - - 5.8932
    - 4.8886
  - - 1.6791
    - 1.0555
  - - 5.3767
    - 5.1215
  - - 3.5298
    - 1.3223
  - - 4.027
    - -0.6377
  - - 0.6969
    - 1.3463
