# generated world hard-1-209 (rover_bringup.worlds)
scenario:
  name: hard-1-209
  seed: 557736059
  start:
  - 0.4731
  - 3.2833
  - -0.27439
  goal:
  - 4.0177
  - 2.2855
  duration_s: 340.9
  rough_regions:
  - x_m: 2.8343
    y_m: 2.4624
    radius_m: 0.8569
    strength_c_c: 1.9767
    sharpness_l_c: 40.0
  landmarks:
  - - 2.4637
    - 1.045
  - - 0.4216
    - 5.0424
  - - 4.5285
    - 0.4618
  - - 4.2225
    - 0.5723
  - - 3.7564
    - 2.9868
  - - 0.4192
    - 5.0456
  - - 1.7895
    - 0.3254
  - - 3.5926
    - 3.9914
  - - 0.0942
    - 2.6912
  - - -0.4744
    - 1.8689
