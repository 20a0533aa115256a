# generated world hard-1-53 (rover_bringup.worlds)
scenario:
  name: hard-1-53
  seed: 995837038
  start:
  - 9.8986
  - 6.32
  - 3.059817
  goal:
  - 8.3742
  - 10.2005
  duration_s: 370.2
  rough_regions:
  - x_m: 8.7328
    y_m: 8.8966
    radius_m: 0.413
    strength_c_c: 2.2147
    sharpness_l_c: 40.0
  - x_m: 8.9976
    y_m: 7.2603
    radius_m: 0.903
    strength_c_c: 2.3651
    sharpness_l_c: 40.0
  landmarks:
  - - 7.4686
    - 9.7351
  - - 7.4704
    - 8.5143
  - - 9.171
    - 9.895
  - - 9.6143
    - 11.0144
  - - 6.1891
    - 9.2635
  - - 9.2663
    - 10.6245
  - - 9.4721
    - 9.6153
  - - 10.6188
    - 10.4569
  - - 8.5737
    - 5.7657
  - - 8.4649
    - 8.3115
  - - 7.6029
    - 5.3875
  - - 8.6954
    - 6.8405
