# generated world hard-1-255 (rover_bringup.worlds)
scenario:
  name: hard-1-255
  seed: 1913137290
  start:
  - 0.4895
  - 5.3979
  - 0.630526
  goal:
  - -1.5
  - 9.6416
  duration_s: 401.2
  rough_regions: []
  landmarks:
  - - -3.3125
    - 8.7605
  - - 0.2766
    - 7.4875
  - - 1.2215
    - 7.3807
  - - -2.7306
    - 9.5602
  - - 0.1195
    - 7.8218
