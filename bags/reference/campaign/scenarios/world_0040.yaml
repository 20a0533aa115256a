# generated world standard-1-40 (rover_bringup.worlds)
scenario:
  name: standard-1-40
  seed: 882833332
  start:
  - 2.8559
  - 1.6887
  - -1.819705
  goal:
  - 4.5
  - -5.479
  duration_s: 561.2
  rough_regions:
  - x_m: 4.054
    y_m: -1.9517
    radius_m: 0.762
    strength_c_c: 1.428
    sharpness_l_c: 40.0
  landmarks:
  - - 0.7689
    - -0.0888
  - - 2.661
    - -6.5709
  - - 5.9599
    - -4.5419
  - - 5.0188
    - 0.5479
  - - 6.7001
    - -5.7363
