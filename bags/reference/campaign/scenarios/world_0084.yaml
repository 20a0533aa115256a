# generated world standard-1-84 (rover_bringup.worlds)
scenario:
  name: standard-1-84
  seed: 1989842537
  start:
  - 0.7279
  - 8.9274
  - -0.631431
  goal:
  - 6.225
  - 12.7474
  duration_s: 521.6
  rough_regions:
  - x_m: 5.0766
    y_m: 12.2936
    radius_m: 0.4729
    strength_c_c: 2.2572
    sharpness_l_c: 40.0
  landmarks:
  - - 4.0557
    - 8.4126
  - - 4.4882
    - 9.551
  - - 1.4877
    - 6.8746
  - - 1.9107
    - 10.8334
  - - 5.9197
    - 9.8265
  - - 3.8019
    - 11.8793
  - - 4.4131
    - 10.6628
