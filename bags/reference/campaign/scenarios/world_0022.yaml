# generated world standard-1-22 (rover_bringup.worlds)
scenario:
  name: standard-1-22
  seed: 220338085
  start:
  - 9.007
  - 2.7112
  - 0.70391
  goal:
  - 13.3907
  - 6.4329
  duration_s: 465.0
  rough_regions:
  - x_m: 11.2398
    y_m: 4.2879
    radius_m: 0.6641
    strength_c_c: 1.4121
    sharpness_l_c: 40.0
  landmarks:
  - - 11.8755
    - 6.8976
  - - 8.675
    - 4.1071
  - - 13.803
    - 5.4561
