# generated world hard-1-95 (rover_bringup.worlds)
scenario:
  name: hard-1-95
  seed: 926771951
  start:
  - 0.9429
  - 1.7399
  - 1.040109
  goal:
  - -1.2394
  - 5.7626
  duration_s: 394.6
  rough_regions:
  - x_m: -0.112
    y_m: 4.0495
    radius_m: 0.3688
    strength_c_c: 1.2566
    sharpness_l_c: 40.0
  landmarks:
  - - 1.3913
    - 3.9395
  - - -1.6697
    - 5.1111
  - - -2.208
    - 5.6226
  - - -1.1532
    - 4.1929
  - - 1.8628
    - 4.3737
  - - -1.2303
    - 1.0619
  - - 0.6793
    - 4.6269
  - - -0.4699
    - 2.5908
  - - 2.8568
    - 2.3556
  - - 0.7397
    - 4.3058
