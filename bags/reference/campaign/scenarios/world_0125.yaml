# generated world hard-1-125 (rover_bringup.worlds)
scenario:
  name: hard-1-125
  seed: 905678519
  start:
  - 6.6066
  - 5.0794
  - 2.104034
  goal:
  - 1.693
  - 6.4193
  duration_s: 425.6
  rough_regions: []
  landmarks:
  - - 4.9735
    - 7.5577
  - - 4.615
    - 4.0674
  - - 7.1229
    - 3.789
  - - 2.3541
    - 4.0528
  - - 2.3394
    - 4.2642
  - - 6.1362
    - 6.3398
