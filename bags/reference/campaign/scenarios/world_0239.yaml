# generated world hard-1-239 (rover_bringup.worlds)
scenario:
  name: hard-1-239
  seed: 1038486617
  start:
  - 5.0396
  - 8.7507
  - 1.915176
  goal:
  - 2.5459
  - 15.7034
  duration_s: 563.2
  rough_regions: []
  landmarks:
  - - 4.737
    - 15.2001
  - - 6.5495
    - 8.7551
  - - 0.8188
    - 15.3364
