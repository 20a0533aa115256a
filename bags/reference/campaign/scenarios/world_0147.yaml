# generated world hard-1-147 (rover_bringup.worlds)
scenario:
  name: hard-1-147
  seed: 1500138451
  start:
  - 3.0644
  - 0.4202
  - -2.595436
  goal:
  - 0.3072
  - -4.7636
  duration_s: 472.3
  rough_regions: []
  landmarks:
  - - 4.9069
    - -0.8505
  - - 2.8253
    - -2.9218
  - - 2.3663
    - 0.5224
  - - 3.3761
    - -3.2968
  - - 4.072
    - -2.5388
  - - -0.8191
    - -1.706
  - - 4.4217
    - -1.8349
  - - 3.571
    - -1.7032
