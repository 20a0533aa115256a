# generated world hard-1-245 (rover_bringup.worlds)
scenario:
  name: hard-1-245
  seed: 1028111172
  start:
  - 3.0501
  - 8.4249
  - -0.721676
  goal:
  - 5.985
  - 5.8421
  duration_s: 354.6
  rough_regions:
  - x_m: 5.0635
    y_m: 6.4528
    radius_m: 0.4443
    strength_c_c: 2.3341
    sharpness_l_c: 40.0
  landmarks:
  - - 3.9425
    - 8.7796
  - - 5.9592
    - 7.3262
  - - 0.7976
    - 7.3655
  - - 3.8933
    - 9.4023
  - - 3.8127
    - 9.3258
  - - 2.5057
    - 5.7829
