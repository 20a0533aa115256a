# generated world hard-1-215 (rover_bringup.worlds)
scenario:
  name: hard-1-215
  seed: 1630477592
  start:
  - 3.8449
  - 9.0144
  - 0.605563
  goal:
  - 6.7517
  - 5.4733
  duration_s: 394.9
  rough_regions:
  - x_m: 5.7846
    y_m: 6.6856
    radius_m: 0.423
    strength_c_c: 1.2958
    sharpness_l_c: 40.0
  landmarks:
  - - 3.8673
    - 7.6186
  - - 4.7447
    - 9.5139
  - - 7.0856
    - 6.486
  - - 7.6457
    - 7.8935
  - - 8.3478
    - 6.3896
  - - 4.8253
    - 4.8005
  - - 6.0469
    - 9.2738
  - - 6.6764
    - 8.2683
