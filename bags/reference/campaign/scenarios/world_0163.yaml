# generated world hard-1-163 (rover_bringup.worlds)
scenario:
  name: hard-1-163
  seed: 2086209319
  start:
  - 6.2067
  - 4.3548
  - -0.184266
  goal:
  - 13.8546
  - 2.1641
  duration_s: 597.3
  rough_regions:
  - x_m: 8.5959
    y_m: 3.421
    radius_m: 0.4766
    strength_c_c: 2.0132
    sharpness_l_c: 40.0
  landmarks:
  - - 8.6031
    - 5.4103
  - - 8.0303
    - 6.244
  - - 6.7125
    - 3.4437
  - - 6.6683
    - 6.1097
  - - 12.9965
    - 0.1144
