# generated world standard-1-108 (rover_bringup.worlds)
scenario:
  name: standard-1-108
  seed: 1855876843
  start:
  - 7.5792
  - 7.7611
  - 2.021566
  goal:
  - -1.3254
  - 8.4645
  duration_s: 655.9
  rough_regions:
  - x_m: 1.41
    y_m: 8.2609
    radius_m: 0.4784
    strength_c_c: 1.4551
    sharpness_l_c: 40.0
  landmarks:
  - - 2.6684
    - 7.2571
  - - 3.9168
    - 10.0256
  - - 5.1336
    - 6.0487
  - - 2.6783
    - 6.0305
  - - 0.2848
    - 10.0578
