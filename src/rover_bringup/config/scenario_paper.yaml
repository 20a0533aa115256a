# The paper's scenario (Table II) with the values the paper leaves open chosen by us.
scenario:
  name: paper
  seed: 1                      # ours
  start: [1.0, 3.0, 0.0]       # x, y [m] paper Table II; psi = 0 rad ours
  goal: [7.0, 4.0]             # paper Table II
  duration_s: 400.0            # ours: run time limit
  rough_regions:               # eq. (44): centre ours (on the straight start-goal line), radius 0.5 m (NOTES), C_c/L_c paper
    - {x_m: 2.15, y_m: 3.1917, radius_m: 0.5, strength_c_c: 1.5, sharpness_l_c: 40.0}
  landmarks:                   # ours: obstacles for EKF-SLAM around the route
    - [1.6, 1.9]
    - [2.6, 4.6]
    - [3.6, 2.3]
    - [4.4, 5.0]
    - [5.4, 2.7]
    - [6.2, 5.3]
    - [7.6, 3.0]
    - [8.0, 4.8]
