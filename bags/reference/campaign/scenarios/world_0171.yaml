# generated world hard-1-171 (rover_bringup.worlds)
scenario:
  name: hard-1-171
  seed: 376399507
  start:
  - 9.7084
  - 3.6573
  - -2.345762
  goal:
  - 3.8356
  - 5.9918
  duration_s: 499.2
  rough_regions: []
  landmarks:
  - - 9.6986
    - 1.5673
  - - 8.1903
    - 2.5833
  - - 9.1253
    - 2.483
