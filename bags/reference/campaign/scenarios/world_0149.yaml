# generated world hard-1-149 (rover_bringup.worlds)
scenario:
  name: hard-1-149
  seed: 1922776887
  start:
  - 4.4656
  - 8.8187
  - 1.927798
  goal:
  - -4.3343
  - 11.125
  duration_s: 665.8
  rough_regions: []
  landmarks:
  - - 4.2461
    - 10.1608
  - - 2.4501
    - 7.0845
  - - -4.5344
    - 8.7647
  - - -2.8048
    - 11.7894
  - - 5.8768
    - 10.3058
  - - -4.7696
    - 9.0153
  - - -4.4909
    - 9.3402
