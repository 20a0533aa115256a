# generated world hard-1-5 (rover_bringup.worlds)
scenario:
  name: hard-1-5
  seed: 1803284674
  start:
  - 9.18
  - 8.6948
  - -2.122166
  goal:
  - 13.4803
  - 4.9584
  duration_s: 461.8
  rough_regions:
  - x_m: 12.5385
    y_m: 6.1889
    radius_m: 0.6221
    strength_c_c: 2.3274
    sharpness_l_c: 40.0
  landmarks:
  - - 13.793
    - 7.848
  - - 9.6289
    - 9.5387
  - - 9.6774
    - 6.4719
  - - 14.8365
    - 6.455
  - - 14.457
    - 7.219
  - - 12.2474
    - 3.0379
  - - 11.7743
    - 5.4509
  - - 10.9572
    - 4.9128
