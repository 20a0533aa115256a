# generated world standard-1-32 (rover_bringup.worlds)
scenario:
  name: standard-1-32
  seed: 643042729
  start:
  - 6.3578
  - 4.7959
  - 0.97613
  goal:
  - 7.9786
  - 9.8236
  duration_s: 437.0
  rough_regions:
  - x_m: 7.5767
    y_m: 8.5458
    radius_m: 0.8232
    strength_c_c: 1.4794
    sharpness_l_c: 40.0
  landmarks:
  - - 7.7949
    - 5.316
  - - 8.1685
    - 4.9901
  - - 6.2822
    - 9.2667
  - - 9.1663
    - 6.8769
  - - 8.5474
    - 4.1779
  - - 4.8125
    - 6.0525
  - - 8.4972
    - 9.3574
  - - 5.8404
    - 10.0284
  - - 8.2498
    - 7.9693
