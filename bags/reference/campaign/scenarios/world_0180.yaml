# generated world standard-1-180 (rover_bringup.worlds)
scenario:
  name: standard-1-180
  seed: 741878933
  start:
  - 9.7734
  - 7.596
  - -0.893357
  goal:
  - 16.1365
  - 5.2773
  duration_s: 526.3
  rough_regions:
  - x_m: 14.8106
    y_m: 5.3213
    radius_m: 0.7288
    strength_c_c: 2.3904
    sharpness_l_c: 40.0
  - x_m: 13.1214
    y_m: 6.4036
    radius_m: 0.3328
    strength_c_c: 1.6182
    sharpness_l_c: 40.0
  landmarks:
  - - 15.9483
    - 7.8341
  - - 13.5579
    - 8.4066
  - - 12.5031
    - 4.4604
  - - 9.2791
    - 9.0741
  - - 16.7494
    - 6.0646
  - - 8.6768
    - 6.1701
