# generated world hard-1-233 (rover_bringup.worlds)
scenario:
  name: hard-1-233
  seed: 1512631935
  start:
  - 8.0703
  - 0.8079
  - -0.867727
  goal:
  - 6.2567
  - -8.6632
  duration_s: 698.6
  rough_regions: []
  landmarks:
  - - 9.6586
    - 1.1678
  - - 6.6813
    - -2.0154
  - - 6.573
    - -0.4712
  - - 9.756
    - 0.1814
