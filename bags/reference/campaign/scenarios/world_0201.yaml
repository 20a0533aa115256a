# generated world hard-1-201 (rover_bringup.worlds)
scenario:
  name: hard-1-201
  seed: 1300482800
  start:
  - 6.8728
  - 9.6043
  - 0.00796
  goal:
  - 8.7611
  - 5.1048
  duration_s: 412.8
  rough_regions: []
  landmarks:
  - - 6.4093
    - 5.972
  - - 6.3013
    - 6.9646
  - - 10.791
    - 5.6047
  - - 8.3004
    - 8.2307
  - - 9.2118
    - 6.1476
  - - 6.9293
    - 4.5581
