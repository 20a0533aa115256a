# generated world standard-1-54 (rover_bringup.worlds)
scenario:
  name: standard-1-54
  seed: 1669486753
  start:
  - 9.8667
  - 9.9732
  - -0.304417
  goal:
  - 13.5682
  - 13.651
  duration_s: 433.1
  rough_regions:
  - x_m: 11.0358
    y_m: 10.8661
    radius_m: 0.49
    strength_c_c: 2.0535
    sharpness_l_c: 40.0
  landmarks:
  - - 12.6101
    - 13.8401
  - - 11.1297
    - 8.3418
  - - 13.5779
    - 11.0114
