# generated world standard-1-208 (rover_bringup.worlds)
scenario:
  name: standard-1-208
  seed: 840416555
  start:
  - 2.5927
  - 3.2485
  - -0.811753
  goal:
  - 6.3758
  - -0.7395
  duration_s: 449.8
  rough_regions:
  - x_m: 5.4428
    y_m: 0.8574
    radius_m: 0.7657
    strength_c_c: 1.7227
    sharpness_l_c: 40.0
  landmarks:
  - - 6.353
    - 1.7613
  - - 3.1004
    - 1.3357
  - - 5.1646
    - 1.5467
  - - 7.3333
    - 0.6557
  - - 3.8802
    - 5.2272
  - - 6.8298
    - 1.8291
  - - 4.2055
    - -1.2166
  - - 0.8888
    - 2.5094
