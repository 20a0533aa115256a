# generated world hard-1-1 (rover_bringup.worlds)
scenario:
  name: hard-1-1
  seed: 1329504005
  start:
  - 6.119
  - 5.0763
  - -1.461734
  goal:
  - 3.1629
  - 0.6494
  duration_s: 439.4
  rough_regions:
  - x_m: 4.0239
    y_m: 1.5925
    radius_m: 0.3537
    strength_c_c: 2.2588
    sharpness_l_c: 40.0
  - x_m: 5.5329
    y_m: 4.0046
    radius_m: 0.3202
    strength_c_c: 2.3241
    sharpness_l_c: 40.0
  landmarks:
  - - 3.9024
    - -0.859
  - - 8.3093
    - 4.6146
  - - 5.3883
    - 0.4746
  - - 3.4535
    - 3.7684
  - - 7.1177
    - 2.3966
  - - 5.8559
    - 2.4728
  - - 4.8388
    - 6.5811
  - - 6.9463
    - 2.755
  - - 5.9083
    - 1.9916
  - - 3.8139
    - 5.2923
  - - 1.6808
    - 2.7439
