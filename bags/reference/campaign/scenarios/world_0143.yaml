# generated world hard-1-143 (rover_bringup.worlds)
scenario:
  name: hard-1-143
  seed: 1837654767
  start:
  - 7.7162
  - 3.236
  - 1.536943
  goal:
  - 10.4138
  - 7.5508
  duration_s: 425.3
  rough_regions:
  - x_m: 9.6983
    y_m: 6.58
    radius_m: 0.633
    strength_c_c: 1.4222
    sharpness_l_c: 40.0
  landmarks:
  - - 9.4995
    - 4.7589
  - - 9.2164
    - 2.6447
  - - 11.8334
    - 7.5074
  - - 7.7266
    - 6.4239
  - - 10.1355
    - 8.5837
  - - 9.4311
    - 3.3226
  - - 6.0768
    - 3.1605
  - - 7.9184
    - 5.0539
  - - 11.2054
    - 4.8733
