# generated world standard-1-242 (rover_bringup.worlds)
scenario:
  name: standard-1-242
  seed: 1166522179
  start:
  - 4.6937
  - 4.3959
  - 0.572094
  goal:
  - 13.351
  - 4.165
  duration_s: 639.6
  rough_regions:
  - x_m: 10.6862
    y_m: 4.6303
    radius_m: 0.6871
    strength_c_c: 1.6804
    sharpness_l_c: 40.0
  - x_m: 7.9675
    y_m: 4.1449
    radius_m: 0.4193
    strength_c_c: 1.3628
    sharpness_l_c: 40.0
  landmarks:
  - - 12.0849
    - 6.5933
  - - 9.4791
    - 1.8102
  - - 4.8786
    - 5.505
  - - 9.3886
    - 3.3287
  - - 4.4655
    - 6.1344
  - - 8.3279
    - 6.0548
  - - 7.2771
    - 2.2393
  - - 4.1395
    - 6.0019
