# generated world hard-1-47 (rover_bringup.worlds)
scenario:
  name: hard-1-47
  seed: 276212576
  start:
  - 0.2115
  - 5.5458
  - 2.465891
  goal:
  - -2.9237
  - 4.1022
  duration_s: 327.1
  rough_regions:
  - x_m: -1.6672
    y_m: 4.2079
    radius_m: 0.7811
    strength_c_c: 2.1155
    sharpness_l_c: 40.0
  landmarks:
  - - -3.5526
    - 4.7901
  - - -3.2023
    - 3.096
  - - -2.6779
    - 2.1585
