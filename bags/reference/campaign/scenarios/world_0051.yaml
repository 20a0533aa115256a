# generated world hard-1-51 (rover_bringup.worlds)
scenario:
  name: hard-1-51
  seed: 171118688
  start:
  - 0.6871
  - 0.7532
  - 1.883709
  goal:
  - 2.915
  - 7.952
  duration_s: 572.1
  rough_regions:
  - x_m: 2.4873
    y_m: 6.8069
    radius_m: 0.6007
    strength_c_c: 2.3645
    sharpness_l_c: 40.0
  landmarks:
  - - -0.4656
    - 5.1059
  - - 1.8503
    - 6.9024
  - - 3.3753
    - 4.5695
  - - 1.3374
    - 0.761
  - - 2.8848
    - 4.2671
  - - 2.5781
    - 4.3049
  - - 3.4965
    - 3.4585
  - - 2.7038
    - 1.1402
  - - 2.1078
    - 1.495
