# generated world hard-1-153 (rover_bringup.worlds)
scenario:
  name: hard-1-153
  seed: 778064774
  start:
  - 2.2453
  - 6.398
  - -2.121963
  goal:
  - 5.7572
  - -1.8085
  duration_s: 655.6
  rough_regions: []
  landmarks:
  - - 2.3582
    - 3.6334
  - - 3.3668
    - 6.8835
  - - 4.0266
    - 7.6656
  - - 7.505
    - -0.1306
  - - 6.6363
    - 1.9635
