# generated world hard-1-241 (rover_bringup.worlds)
scenario:
  name: hard-1-241
  seed: 2136484101
  start:
  - 2.0867
  - 8.8282
  - 1.76666
  goal:
  - 0.8306
  - 15.1593
  duration_s: 507.3
  rough_regions:
  - x_m: 1.4801
    y_m: 13.7675
    radius_m: 0.6788
    strength_c_c: 1.6828
    sharpness_l_c: 40.0
  landmarks:
  - - 2.6249
    - 10.3959
  - - 3.0043
    - 10.7879
  - - -1.1983
    - 14.1861
  - - 3.0433
    - 9.682
