# generated world hard-1-37 (rover_bringup.worlds)
scenario:
  name: hard-1-37
  seed: 1417020121
  start:
  - 6.0766
  - 3.0089
  - -2.096764
  goal:
  - -0.7812
  - -1.0807
  duration_s: 599.1
  rough_regions: []
  landmarks:
  - - 3.9293
    - 4.08
  - - 2.4196
    - -1.7989
  - - 5.234
    - 4.5522
  - - 3.975
    - 4.5992
  - - -1.2647
    - 1.3533
  - - 6.4267
    - 0.9421
  - - 2.0066
    - -0.1238
  - - 4.3305
    - 0.6206
  - - -0.498
    - -1.9993
