# generated world hard-1-39 (rover_bringup.worlds)
scenario:
  name: hard-1-39
  seed: 931742346
  start:
  - 7.354
  - 0.8943
  - -0.152577
  goal:
  - 8.5898
  - 7.6329
  duration_s: 531.1
  rough_regions:
  - x_m: 8.4551
    y_m: 5.8613
    radius_m: 0.4717
    strength_c_c: 1.2607
    sharpness_l_c: 40.0
  landmarks:
  - - 10.5466
    - 4.6669
  - - 9.1999
    - 0.8534
  - - 6.9344
    - 8.2626
  - - 5.7753
    - 1.0517
  - - 6.0445
    - 1.9186
  - - 9.5009
    - 1.6673
  - - 8.9833
    - 1.9606
  - - 9.1731
    - 1.0667
