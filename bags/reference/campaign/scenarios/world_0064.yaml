# generated world standard-1-64 (rover_bringup.worlds)
scenario:
  name: standard-1-64
  seed: 1742185132
  start:
  - 3.1317
  - 7.6295
  - 0.604973
  goal:
  - 2.5678
  - 14.3036
  duration_s: 521.9
  rough_regions:
  - x_m: 2.9646
    y_m: 12.7685
    radius_m: 0.7369
    strength_c_c: 1.9224
    sharpness_l_c: 40.0
  landmarks:
  - - 3.4881
    - 11.4766
  - - 5.0234
    - 8.1127
  - - 0.2361
    - 14.4615
  - - 4.7339
    - 11.4014
  - - 1.587
    - 11.7584
  - - 5.3078
    - 9.635
  - - 3.6236
    - 14.3075
  - - 1.2763
    - 8.2918
  - - 4.5888
    - 13.8998
