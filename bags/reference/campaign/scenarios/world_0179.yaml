# generated world hard-1-179 (rover_bringup.worlds)
scenario:
  name: hard-1-179
  seed: 1988625760
  start:
  - 1.2924
  - 8.1493
  - 0.456963
  goal:
  - 7.3085
  - 0.7043
  duration_s: 694.3
  rough_regions: []
  landmarks:
  - - 3.4952
    - 8.7803
  - - 4.8715
    - 0.959
  - - 0.9269
    - 5.0494
