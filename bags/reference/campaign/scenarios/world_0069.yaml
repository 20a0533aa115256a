# generated world hard-1-69 (rover_bringup.worlds)
scenario:
  name: hard-1-69
  seed: 1859436958
  start:
  - 2.1745
  - 8.2452
  - 0.69645
  goal:
  - 6.2759
  - 6.6254
  duration_s: 384.6
  rough_regions: []
  landmarks:
  - - 1.6324
    - 6.3491
  - - 6.6577
    - 8.9823
  - - 4.8292
    - 6.1509
  - - 4.2687
    - 9.0231
