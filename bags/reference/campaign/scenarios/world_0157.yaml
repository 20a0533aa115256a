# generated world hard-1-157 (rover_bringup.worlds)
scenario:
  name: hard-1-157
  seed: 618682363
  start:
  - 3.5016
  - 4.2695
  - 2.439203
  goal:
  - -1.5577
  - 9.721
  duration_s: 566.2
  rough_regions: []
  landmarks:
  - - -1.6664
    - 7.4752
  - - -0.8087
    - 5.2684
  - - -3.1086
    - 8.8128
  - - 1.2402
    - 3.3412
  - - -1.2472
    - 5.8939
