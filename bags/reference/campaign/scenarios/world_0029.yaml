# generated world hard-1-29 (rover_bringup.worlds)
scenario:
  name: hard-1-29
  seed: 735508377
  start:
  - 0.0347
  - 3.6717
  - -1.312215
  goal:
  - 2.7652
  - -5.3092
  duration_s: 683.2
  rough_regions:
  - x_m: 2.6212
    y_m: -3.9269
    radius_m: 0.7285
    strength_c_c: 1.9393
    sharpness_l_c: 40.0
  - x_m: 0.8072
    y_m: 1.6744
    radius_m: 0.7445
    strength_c_c: 2.4764
    sharpness_l_c: 40.0
  landmarks:
  - - 2.3199
    - -0.6958
  - - 1.238
    - -4.4799
  - - 2.9226
    - 1.9651
  - - 4.1869
    - -4.9297
  - - 0.8996
    - -3.8653
  - - 0.8501
    - 3.819
  - - 1.8957
    - 4.6303
  - - 0.6935
    - -2.9105
