# generated world hard-1-263 (rover_bringup.worlds)
scenario:
  name: hard-1-263
  seed: 2074087570
  start:
  - 3.4108
  - 5.8277
  - -3.026211
  goal:
  - -4.2247
  - 5.7987
  duration_s: 578.1
  rough_regions: []
  landmarks:
  - - 2.0415
    - 6.8553
  - - -2.2161
    - 7.0574
  - - -3.5461
    - 3.8796
  - - -3.1303
    - 6.6865
  - - 1.2022
    - 6.7171
  - - -2.8556
    - 6.8247
