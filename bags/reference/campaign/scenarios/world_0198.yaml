# generated world standard-1-198 (rover_bringup.worlds)
scenario:
  name: standard-1-198
  seed: 1068390296
  start:
  - 2.8102
  - 7.5328
  - -2.968219
  goal:
  - -3.9547
  - 10.6685
  duration_s: 567.4
  rough_regions:
  - x_m: -2.6031
    y_m: 10.0821
    radius_m: 0.7548
    strength_c_c: 2.2425
    sharpness_l_c: 40.0
  landmarks:
  - - -0.8881
    - 7.8546
  - - 3.1055
    - 9.5575
  - - 3.7599
    - 8.355
  - - 0.0378
    - 10.2562
  - - -4.3397
    - 8.1489
  - - 1.1701
    - 10.074
  - - -2.6841
    - 8.7166
