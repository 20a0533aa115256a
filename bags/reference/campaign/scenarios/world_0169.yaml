# generated world hard-1-169 (rover_bringup.worlds)
scenario:
  name: hard-1-169
  seed: 442674145
  start:
  - 7.0179
  - 5.5966
  - 0.735212
  goal:
  - 11.2219
  - 9.3985
  duration_s: 460.1
  rough_regions:
  - x_m: 8.4422
    y_m: 7.421
    radius_m: 0.7161
    strength_c_c: 1.7753
    sharpness_l_c: 40.0
  landmarks:
  - - 7.0402
    - 7.0217
  - - 11.9124
    - 8.6136
  - - 7.1194
    - 4.1739
  - - 8.8811
    - 5.9965
  - - 4.9456
    - 6.5232
  - - 12.8416
    - 7.6216
  - - 11.5899
    - 7.224
  - - 9.8664
    - 7.2112
  - - 10.3507
    - 7.1589
  - - 12.8147
    - 8.7058
