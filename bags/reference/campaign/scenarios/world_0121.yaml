# generated world hard-1-121 (rover_bringup.worlds)
scenario:
  name: hard-1-121
  seed: 1076379863
  start:
  - 0.9911
  - 7.1092
  - 0.677049
  goal:
  - 3.6246
  - 9.226
  duration_s: 322.7
  rough_regions:
  - x_m: 2.9362
    y_m: 8.2139
    radius_m: 0.846
    strength_c_c: 1.2607
    sharpness_l_c: 40.0
  landmarks:
  - - 1.457
    - 9.7364
  - - 2.04
    - 9.1036
  - - 3.3203
    - 6.5545
  - - -0.7009
    - 8.6697
  - - 1.1764
    - 8.9918
  - - 3.0668
    - 11.1673
  - - 3.4775
    - 6.0791
  - - -0.3312
    - 7.6374
  - - 3.7657
    - 8.0777
  - - 2.5931
    - 7.0176
  - - 1.6127
    - 9.0849
