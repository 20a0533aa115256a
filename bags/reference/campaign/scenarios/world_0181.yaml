# generated world hard-1-181 (rover_bringup.worlds)
scenario:
  name: hard-1-181
  seed: 1262866620
  start:
  - 1.7961
  - 5.2289
  - -0.441409
  goal:
  - 10.5745
  - 1.0811
  duration_s: 702.5
  rough_regions: []
  landmarks:
  - - 10.7498
    - -0.6415
  - - 3.7063
    - 6.4801
  - - 6.9966
    - 0.143
  - - 9.79
    - 2.8652
  - - 8.2404
    - 3.5705
  - - 8.104
    - 0.4948
  - - 2.9916
    - 5.406
