# generated world standard-1-252 (rover_bringup.worlds)
scenario:
  name: standard-1-252
  seed: 832382998
  start:
  - 4.2263
  - 6.3867
  - -1.89942
  goal:
  - 7.7123
  - 1.9427
  duration_s: 458.9
  rough_regions:
  - x_m: 6.6257
    y_m: 2.9641
    radius_m: 0.8191
    strength_c_c: 1.8842
    sharpness_l_c: 40.0
  landmarks:
  - - 6.3675
    - 0.3966
  - - 5.0264
    - 7.4177
  - - 9.5833
    - 2.8494
  - - 7.3856
    - 0.5189
  - - 5.5835
    - 0.9058
  - - 5.9825
    - 2.7975
  - - 6.6634
    - 2.179
  - - 4.4814
    - 3.0811
  - - 3.9619
    - 2.7895
