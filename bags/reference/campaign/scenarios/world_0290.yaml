# generated world standard-1-290 (rover_bringup.worlds)
scenario:
  name: standard-1-290
  seed: 1507899642
  start:
  - 5.7472
  - 6.7195
  - -2.467726
  goal:
  - 6.5832
  - 1.9724
  duration_s: 409.2
  rough_regions:
  - x_m: 6.0485
    y_m: 4.6166
    radius_m: 0.3589
    strength_c_c: 1.9176
    sharpness_l_c: 40.0
  landmarks:
  - - 3.8642
    - 3.1665
  - - 7.0207
    - 3.4517
  - - 4.415
    - 5.3298
  - - 8.6994
    - 3.8954
  - - 5.0216
    - 3.9253
