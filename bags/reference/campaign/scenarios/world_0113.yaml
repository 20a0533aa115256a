# generated world hard-1-113 (rover_bringup.worlds)
scenario:
  name: hard-1-113
  seed: 2111067535
  start:
  - 4.2666
  - 9.2586
  - 1.949657
  goal:
  - 1.2975
  - 16.4537
  duration_s: 587.0
  rough_regions: []
  landmarks:
  - - 5.3063
    - 9.3545
  - - 0.221
    - 13.5276
  - - 1.0985
    - 14.7366
  - - 0.355
    - 14.7545
