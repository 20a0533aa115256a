# generated world standard-1-146 (rover_bringup.worlds)
scenario:
  name: standard-1-146
  seed: 1655694906
  start:
  - 1.5522
  - 4.7566
  - 0.233445
  goal:
  - 1.2108
  - 9.8241
  duration_s: 424.7
  rough_regions:
  - x_m: 1.862
    y_m: 6.798
    radius_m: 0.8032
    strength_c_c: 2.4326
    sharpness_l_c: 40.0
  landmarks:
  - - 0.5975
    - 8.5982
  - - 2.181
    - 9.1415
  - - -0.7646
    - 8.0871
  - - -0.679
    - 10.4974
  - - 2.6768
    - 6.2439
  - - 2.5303
    - 5.8026
  - - -0.1547
    - 9.3737
  - - 2.9725
    - 9.6171
  - - 0.6014
    - 6.1182
