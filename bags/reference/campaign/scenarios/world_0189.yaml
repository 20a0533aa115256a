# generated world hard-1-189 (rover_bringup.worlds)
scenario:
  name: hard-1-189
  seed: 269259922
  start:
  - 3.6265
  - 4.6803
  - 0.124626
  goal:
  - 11.8283
  - 5.7077
  duration_s: 616.0
  rough_regions:
  - x_m: 10.6284
    y_m: 5.6336
    radius_m: 0.486
    strength_c_c: 1.3672
    sharpness_l_c: 40.0
  - x_m: 6.0032
    y_m: 4.9477
    radius_m: 0.5748
    strength_c_c: 1.5715
    sharpness_l_c: 40.0
  landmarks:
  - - 7.578
    - 3.9864
  - - 11.8592
    - 3.3391
  - - 8.9665
    - 2.8891
  - - 7.6533
    - 7.3757
  - - 5.9671
    - 2.7143
  - - 8.908
    - 3.6156
  - - 8.4103
    - 6.8195
  - - 7.8853
    - 6.1806
