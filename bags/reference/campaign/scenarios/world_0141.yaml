# generated world hard-1-141 (rover_bringup.worlds)
scenario:
  name: hard-1-141
  seed: 1243916224
  start:
  - 7.2499
  - 6.5583
  - -1.939414
  goal:
  - 13.8697
  - 0.2884
  duration_s: 667.1
  rough_regions: []
  landmarks:
  - - 11.6007
    - -0.6624
  - - 8.7608
    - 1.8102
  - - 6.1989
    - 5.9711
  - - 9.8404
    - 7.2542
