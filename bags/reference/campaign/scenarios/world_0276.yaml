# generated world standard-1-276 (rover_bringup.worlds)
scenario:
  name: standard-1-276
  seed: 1200043520
  start:
  - 4.1361
  - 1.0635
  - 1.160252
  goal:
  - 2.684
  - 6.1849
  duration_s: 439.4
  rough_regions:
  - x_m: 3.5272
    y_m: 4.7889
    radius_m: 0.7665
    strength_c_c: 1.2093
    sharpness_l_c: 40.0
  landmarks:
  - - 4.402
    - 6.4253
  - - 3.0928
    - 1.2292
  - - 5.3609
    - 5.695
  - - 5.0043
    - 6.4403
  - - 6.1997
    - 0.659
