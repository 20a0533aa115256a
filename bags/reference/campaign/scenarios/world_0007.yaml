# generated world hard-1-7 (rover_bringup.worlds)
scenario:
  name: hard-1-7
  seed: 1713282898
  start:
  - 6.1655
  - 6.4478
  - -1.789336
  goal:
  - 9.2231
  - 1.8547
  duration_s: 451.1
  rough_regions:
  - x_m: 8.784
    y_m: 2.8916
    radius_m: 0.5578
    strength_c_c: 1.4948
    sharpness_l_c: 40.0
  landmarks:
  - - 6.6573
    - 4.3512
  - - 9.451
    - 2.8803
  - - 9.8679
    - 2.9692
  - - 8.2364
    - 1.2
  - - 4.655
    - 6.1515
  - - 9.5455
    - 5.5362
  - - 10.594
    - 1.749
  - - 5.3718
    - 5.3711
  - - 6.283
    - 4.6392
  - - 5.874
    - 4.2539
  - - 4.8393
    - 4.4589
