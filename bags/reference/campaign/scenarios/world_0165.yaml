# generated world hard-1-165 (rover_bringup.worlds)
scenario:
  name: hard-1-165
  seed: 1480264925
  start:
  - 6.366
  - 1.2681
  - -0.71816
  goal:
  - 11.2947
  - -3.0387
  duration_s: 512.7
  rough_regions: []
  landmarks:
  - - 7.5858
    - -2.3304
  - - 10.9554
    - -0.5503
  - - 10.495
    - -3.4681
