# generated world standard-1-98 (rover_bringup.worlds)
scenario:
  name: standard-1-98
  seed: 2040080170
  start:
  - 1.3458
  - 8.5477
  - -2.047755
  goal:
  - -0.7407
  - 4.51
  duration_s: 392.7
  rough_regions:
  - x_m: -0.3491
    y_m: 5.6011
    radius_m: 0.6035
    strength_c_c: 2.4116
    sharpness_l_c: 40.0
  landmarks:
  - - 2.2663
    - 7.0459
  - - -1.662
    - 5.0385
  - - 1.7004
    - 5.5003
  - - 1.0179
    - 4.5035
  - - -2.3565
    - 5.3593
