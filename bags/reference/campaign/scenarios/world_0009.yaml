# generated world hard-1-9 (rover_bringup.worlds)
scenario:
  name: hard-1-9
  seed: 1826361327
  start:
  - 5.0549
  - 3.6842
  - -0.441824
  goal:
  - 12.0685
  - 0.3667
  duration_s: 585.5
  rough_regions: []
  landmarks:
  - - 11.6697
    - -1.9774
  - - 5.4
    - 4.803
  - - 9.5801
    - -0.1156
  - - 12.8111
    - 1.7113
