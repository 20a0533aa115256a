# generated world hard-1-279 (rover_bringup.worlds)
scenario:
  name: hard-1-279
  seed: 130891397
  start:
  - 7.152
  - 0.5322
  - -1.53844
  goal:
  - 13.9411
  - -1.2443
  duration_s: 541.1
  rough_regions:
  - x_m: 12.5145
    y_m: -0.8788
    radius_m: 0.457
    strength_c_c: 2.1831
    sharpness_l_c: 40.0
  landmarks:
  - - 10.1013
    - -1.5733
  - - 13.1881
    - 0.2359
  - - 11.2625
    - 0.7749
  - - 9.5758
    - 1.9688
  - - 9.185
    - -1.6228
  - - 7.5797
    - 2.786
  - - 12.6023
    - 0.2781
  - - 7.4542
    - 2.711
  - - 9.8943
    - -2.4325
