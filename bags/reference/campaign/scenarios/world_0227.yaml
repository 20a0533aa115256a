# generated world hard-1-227 (rover_bringup.worlds)
scenario:
  name: hard-1-227
  seed: 1448733007
  start:
  - 4.2663
  - 6.3165
  - -3.121417
  goal:
  - -3.064
  - 6.9154
  duration_s: 561.3
  rough_regions:
  - x_m: -1.8777
    y_m: 6.3097
    radius_m: 0.9531
    strength_c_c: 1.6853
    sharpness_l_c: 40.0
  landmarks:
  - - 2.7942
    - 7.1096
  - - -0.6117
    - 8.2366
  - - -0.0922
    - 8.1853
  - - 4.8389
    - 7.0766
  - - -0.7992
    - 4.5281
