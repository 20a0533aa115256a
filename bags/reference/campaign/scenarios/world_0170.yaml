# generated world standard-1-170 (rover_bringup.worlds)
scenario:
  name: standard-1-170
  seed: 2043773186
  start:
  - 8.1549
  - 5.0678
  - -1.247697
  goal:
  - 8.0489
  - -1.6867
  duration_s: 525.3
  rough_regions:
  - x_m: 8.1692
    y_m: 1.6106
    radius_m: 0.3208
    strength_c_c: 2.4152
    sharpness_l_c: 40.0
  landmarks:
  - - 6.7257
    - -1.958
  - - 9.5188
    - 4.4249
  - - 6.3959
    - 3.6539
  - - 7.1304
    - 0.9916
  - - 9.6449
    - 2.418
  - - 10.288
    - 1.8802
  - - 8.9589
    - 2.272
