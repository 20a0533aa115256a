# generated world standard-1-174 (rover_bringup.worlds)
scenario:
  name: standard-1-174
  seed: 1939892110
  start:
  - 4.1755
  - 7.2261
  - 1.650986
  goal:
  - 10.2602
  - 9.7963
  duration_s: 516.3
  rough_regions:
  - x_m: 8.395
    y_m: 9.2656
    radius_m: 0.7805
    strength_c_c: 2.1556
    sharpness_l_c: 40.0
  - x_m: 6.3464
    y_m: 8.0377
    radius_m: 0.5246
    strength_c_c: 1.2944
    sharpness_l_c: 40.0
  landmarks:
  - - 7.0834
    - 9.2641
  - - 6.0117
    - 10.1256
  - - 6.0921
    - 7.1371
  - - 7.6953
    - 9.7165
  - - 8.7984
    - 6.5121
  - - 8.5727
    - 11.2118
  - - 6.8175
    - 7.486
  - - 6.4125
    - 7.0299
