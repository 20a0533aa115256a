# generated world hard-1-19 (rover_bringup.worlds)
scenario:
  name: hard-1-19
  seed: 1402147773
  start:
  - 8.3751
  - 7.3527
  - -3.067749
  goal:
  - 2.0775
  - 6.8868
  duration_s: 498.9
  rough_regions: []
  landmarks:
  - - 5.6662
    - 8.1004
  - - 4.8342
    - 5.464
  - - 2.3375
    - 8.3339
  - - 6.0232
    - 8.7762
  - - 4.3221
    - 5.1777
  - - 6.6948
    - 7.8844
  - - 8.5991
    - 9.7105
  - - 7.6406
    - 7.9383
