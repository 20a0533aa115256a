# generated world hard-1-217 (rover_bringup.worlds)
scenario:
  name: hard-1-217
  seed: 1590610981
  start:
  - 0.0033
  - 9.4437
  - 1.816739
  goal:
  - -5.4306
  - 9.0254
  duration_s: 447.0
  rough_regions: []
  landmarks:
  - - -3.7879
    - 10.2203
  - - 0.824
    - 11.4361
  - - -4.3243
    - 6.8728
  - - -6.1932
    - 8.2135
  - - 0.2872
    - 10.2592
  - - -6.4233
    - 10.3328
  - - -5.9909
    - 6.9648
