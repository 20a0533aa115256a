# generated world standard-1-88 (rover_bringup.worlds)
scenario:
  name: standard-1-88
  seed: 2079177680
  start:
  - 7.4779
  - 3.3329
  - -0.159397
  goal:
  - 14.6966
  - 4.6852
  duration_s: 560.7
  rough_regions:
  - x_m: 13.5725
    y_m: 4.0502
    radius_m: 0.8138
    strength_c_c: 1.9106
    sharpness_l_c: 40.0
  landmarks:
  - - 8.2632
    - 1.6306
  - - 6.9153
    - 2.272
  - - 13.8634
    - 3.8792
