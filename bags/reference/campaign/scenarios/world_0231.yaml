# generated world hard-1-231 (rover_bringup.worlds)
scenario:
  name: hard-1-231
  seed: 2003186658
  start:
  - 1.0106
  - 7.2881
  - -0.045468
  goal:
  - 7.7081
  - 6.9834
  duration_s: 522.3
  rough_regions:
  - x_m: 5.4298
    y_m: 6.8553
    radius_m: 0.4716
    strength_c_c: 1.3079
    sharpness_l_c: 40.0
  landmarks:
  - - 2.045
    - 6.1616
  - - 5.93
    - 5.7963
  - - 2.7916
    - 5.1999
  - - 3.8333
    - 5.874
  - - 0.5818
    - 4.989
  - - 3.1843
    - 9.6443
  - - 4.2036
    - 6.3304
  - - 4.4407
    - 5.4094
  - - 0.2417
    - 5.7164
