# generated world hard-1-203 (rover_bringup.worlds)
scenario:
  name: hard-1-203
  seed: 120021742
  start:
  - 1.3464
  - 7.45
  - 2.789271
  goal:
  - -6.2927
  - 10.2586
  duration_s: 608.3
  rough_regions: []
  landmarks:
  - - -2.182
    - 10.2831
  - - -6.2981
    - 9.406
  - - 1.9817
    - 9.5662
  - - -2.7327
    - 9.7693
  - - 2.3686
    - 8.7326
  - - -3.2287
    - 11.5811
  - - 2.1217
    - 8.7594
