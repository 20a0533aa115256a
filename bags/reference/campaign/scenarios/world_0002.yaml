# generated world standard-1-2 (rover_bringup.worlds)
scenario:
  name: standard-1-2
  seed: 1571461128
  start:
  - 4.3088
  - 4.2
  - -1.401003
  goal:
  - 5.4102
  - -2.2241
  duration_s: 511.1
  rough_regions:
  - x_m: 5.2204
    y_m: -0.7095
    radius_m: 0.3558
    strength_c_c: 1.4678
    sharpness_l_c: 40.0
  - x_m: 4.595
    y_m: 2.3043
    radius_m: 0.4109
    strength_c_c: 2.3813
    sharpness_l_c: 40.0
  landmarks:
  - - 2.8605
    - 3.5489
  - - 4.0775
    - 0.6814
  - - 4.04
    - -0.8153
  - - 6.412
    - -1.7932
  - - 7.1971
    - -1.8573
  - - 5.3507
    - 5.1639
  - - 2.9146
    - 3.3952
  - - 6.2781
    - -1.2177
