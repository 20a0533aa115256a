# generated world hard-1-287 (rover_bringup.worlds)
scenario:
  name: hard-1-287
  seed: 1490415063
  start:
  - 2.7584
  - 6.1169
  - 1.936298
  goal:
  - -6.0198
  - 4.0018
  duration_s: 661.8
  rough_regions:
  - x_m: -4.9545
    y_m: 4.5528
    radius_m: 0.5987
    strength_c_c: 1.81
    sharpness_l_c: 40.0
  - x_m: -2.4403
    y_m: 4.8294
    radius_m: 0.3943
    strength_c_c: 1.7246
    sharpness_l_c: 40.0
  landmarks:
  - - -2.4717
    - 5.8061
  - - 0.3625
    - 7.4255
  - - 3.6672
    - 3.8732
  - - 1.0781
    - 3.7114
