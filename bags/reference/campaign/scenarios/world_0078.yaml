# generated world standard-1-78 (rover_bringup.worlds)
scenario:
  name: standard-1-78
  seed: 358789943
  start:
  - 4.8898
  - 6.5893
  - 0.488329
  goal:
  - 10.9577
  - 9.8129
  duration_s: 532.3
  rough_regions:
  - x_m: 9.8514
    y_m: 9.2964
    radius_m: 0.8694
    strength_c_c: 1.4877
    sharpness_l_c: 40.0
  - x_m: 6.331
    y_m: 7.6308
    radius_m: 0.5916
    strength_c_c: 1.5377
    sharpness_l_c: 40.0
  landmarks:
  - - 4.5769
    - 7.2827
  - - 5.9242
    - 8.8221
  - - 3.9011
    - 8.5372
  - - 9.3401
    - 6.5494
  - - 6.0612
    - 9.7047
