# generated world hard-1-219 (rover_bringup.worlds)
scenario:
  name: hard-1-219
  seed: 599963733
  start:
  - 1.8827
  - 5.4995
  - -1.156779
  goal:
  - 10.0183
  - 6.5371
  duration_s: 612.1
  rough_regions: []
  landmarks:
  - - 2.0283
    - 3.6696
  - - 8.6945
    - 7.4753
  - - 9.581
    - 5.5975
  - - 7.2284
    - 7.2608
  - - 1.3757
    - 6.5319
  - - 9.5046
    - 8.1735
