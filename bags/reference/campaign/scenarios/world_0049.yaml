# generated world hard-1-49 (rover_bringup.worlds)
scenario:
  name: hard-1-49
  seed: 559249728
  start:
  - 2.5469
  - 7.2669
  - -0.025978
  goal:
  - 2.9986
  - 2.0057
  duration_s: 436.8
  rough_regions: []
  landmarks:
  - - 4.0455
    - 6.2615
  - - 4.0872
    - 5.0658
  - - 4.2944
    - 7.8722
