# generated world hard-1-101 (rover_bringup.worlds)
scenario:
  name: hard-1-101
  seed: 1042375036
  start:
  - 6.5779
  - 4.5805
  - -2.270599
  goal:
  - 6.9563
  - 0.3118
  duration_s: 377.1
  rough_regions:
  - x_m: 7.2709
    y_m: 1.7148
    radius_m: 0.7867
    strength_c_c: 2.2946
    sharpness_l_c: 40.0
  landmarks:
  - - 8.3555
    - 0.9618
  - - 5.9382
    - 4.0958
  - - 4.7657
    - 2.7786
  - - 8.8978
    - 3.8836
  - - 5.3814
    - 3.7261
