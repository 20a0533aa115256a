# generated world hard-1-21 (rover_bringup.worlds)
scenario:
  name: hard-1-21
  seed: 1440318972
  start:
  - 4.3738
  - 8.7163
  - -0.48534
  goal:
  - 12.0332
  - 4.6766
  duration_s: 639.6
  rough_regions: []
  landmarks:
  - - 4.5955
    - 7.2424
  - - 11.8621
    - 5.7387
  - - 5.7024
    - 6.4396
  - - 8.902
    - 4.1844
  - - 10.6961
    - 7.8053
  - - 10.7724
    - 7.407
