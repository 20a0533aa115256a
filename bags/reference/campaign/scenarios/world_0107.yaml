# generated world hard-1-107 (rover_bringup.worlds)
scenario:
  name: hard-1-107
  seed: 1056843563
  start:
  - 5.6206
  - 6.4133
  - 1.518024
  goal:
  - 11.7477
  - 8.2816
  duration_s: 504.3
  rough_regions:
  - x_m: 10.4324
    y_m: 7.5733
    radius_m: 0.7251
    strength_c_c: 1.9107
    sharpness_l_c: 40.0
  landmarks:
  - - 10.4232
    - 6.8894
  - - 10.7936
    - 6.4572
  - - 6.4617
    - 4.5255
  - - 5.8931
    - 5.817
  - - 7.4705
    - 5.4422
  - - 5.3395
    - 7.6564
  - - 12.6423
    - 7.297
