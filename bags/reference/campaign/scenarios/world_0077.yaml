# generated world hard-1-77 (rover_bringup.worlds)
scenario:
  name: hard-1-77
  seed: 1533974920
  start:
  - 4.7773
  - 3.2785
  - 2.194877
  goal:
  - 0.529
  - 9.1782
  duration_s: 556.2
  rough_regions: []
  landmarks:
  - - 2.4363
    - 10.2957
  - - -0.4897
    - 8.4855
  - - 2.9215
    - 7.2613
  - - 6.6312
    - 4.5585
  - - 3.1684
    - 9.6186
  - - 6.0349
    - 3.2404
  - - 3.9838
    - 6.0861
  - - 2.8289
    - 2.0515
  - - 2.5982
    - 4.1201
