# generated world standard-1-192 (rover_bringup.worlds)
scenario:
  name: standard-1-192
  seed: 506862754
  start:
  - 6.7816
  - 0.9619
  - -2.895524
  goal:
  - -0.2692
  - -0.809
  duration_s: 556.2
  rough_regions:
  - x_m: 0.979
    y_m: -0.6114
    radius_m: 0.5321
    strength_c_c: 1.9983
    sharpness_l_c: 40.0
  landmarks:
  - - 4.398
    - -1.847
  - - 2.4298
    - -1.3884
  - - 0.8778
    - -1.2912
  - - 3.6461
    - -1.8855
