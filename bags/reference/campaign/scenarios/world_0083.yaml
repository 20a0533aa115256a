# generated world hard-1-83 (rover_bringup.worlds)
scenario:
  name: hard-1-83
  seed: 1016276380
  start:
  - 0.1847
  - 1.2397
  - -2.426112
  goal:
  - -6.9403
  - 7.4513
  duration_s: 687.2
  rough_regions: []
  landmarks:
  - - 0.4058
    - 2.1929
  - - -0.7951
    - 0.8841
  - - -7.4285
    - 5.3366
  - - -5.911
    - 8.8895
  - - -4.8064
    - 3.392
  - - -5.3939
    - 4.7731
  - - -1.5571
    - 1.1885
  - - -6.064
    - 9.9652
