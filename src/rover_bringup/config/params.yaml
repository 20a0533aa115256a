# Parameters of every node of the rover graph (ROS 2 params file).
# "paper" = a value printed in the paper (Tables I-V); "ours" = a value the paper leaves
# open and we chose (see README, "Paper vs. our choices"). The scenario (start, goal, rough
# regions, landmarks, seed) lives in scenario_*.yaml and overrides the matching values here
# when a node's scenario_file parameter names it.
/**:
  ros__parameters:
    dt_s: 0.09                       # paper Table II: sampling time
    use_sim_time: true               # ours: the simulator publishes /clock
    foreign_publishers: report       # ours: report | refuse a second publisher on a node's topics

simulator:
  ros__parameters:
    clock_mode: lockstep             # ours: lockstep | realtime
    command_timeout_s: 2.0           # ours: lockstep wait before holding the last command
    startup_timeout_s: 30.0          # ours: start barrier / first command wait [s]
    start_barrier_nodes: range_bearing_sensor,dac_observer,ekf_slam,potential_guidance,di_controller  # ours: the graph's other nodes (the launcher adds its own)
    end_run: true                    # ours: end at goal + settle or duration, then exit 0 (the launcher sets false)
    stats_file: ''                   # ours: the launcher sets it (child processes)
    duration_s: 400.0                # ours
    no_progress_s: 120.0             # ours: end as 'no progress for N s' (0 = never)
    substeps: 9                      # ours: 10 ms internal integration step
    seed: 1                          # ours
    start_pose: [1.0, 3.0, 0.0]      # paper (x, y); ours (psi)
    rough_regions: [2.15, 3.1917, 0.5, 1.5, 40.0]   # ours (centre, radius per NOTES); paper C_c, L_c
    mass_kg: 0.480                   # paper Table I
    inertia_kgm2: 0.00594            # paper Table I
    half_length_l_m: 0.075           # paper Table I (2l = 0.150 m)
    half_gauge_b_m: 0.055            # paper Table I (2b = 0.110 m)
    slip_nominal: 0.05               # ours
    slip_rough: 0.25                 # ours
    gravity_mps2: 1.62               # ours (Moon)
    friction_coeff_mu_x: 0.2         # ours
    soil_exponent_n: 1.0             # ours (lunar regolith, Bekker)
    soil_k_c: 1400.0                 # ours
    soil_k_phi: 820000.0             # ours
    track_width_b_w_m: 0.03          # ours
    bulldozing_u: 1.0                # ours
    bulldozing_q_a_n: 0.005          # ours
    odom_speed_std_mps: 0.002        # ours
    odom_yaw_rate_std_radps: 0.005   # ours

range_bearing_sensor:
  ros__parameters:
    seed: 1                          # ours
    landmarks: [1.6, 1.9, 2.6, 4.6, 3.6, 2.3, 4.4, 5.0, 5.4, 2.7, 6.2, 5.3, 7.6, 3.0, 8.0, 4.8]  # ours
    max_range_m: 3.0                 # ours
    min_range_m: 0.05                # ours
    field_of_view_rad: 3.141592653589793   # ours (180 deg)
    range_noise_std_m: 0.01          # paper Table III
    bearing_noise_std_rad: 0.017453292519943295  # paper Table III (1 deg)

dac_observer:
  ros__parameters:
    mass_kg: 0.480                   # paper Table I
    inertia_kgm2: 0.00594            # paper Table I
    observer_q: [1.0, 100.0, 1.0]    # paper Table IV
    observer_r: 1.0                  # paper Table IV
    threshold_on_mps2: 0.4           # paper Table V (z_bar_t1)
    threshold_off_mps2: 0.35         # ours (hysteresis)
    samples_on: 2                    # ours
    samples_off: 5                   # ours
    reorder_window_steps: 10         # ours: steps thrust(k-1) may come after odometry(k)

ekf_slam:
  ros__parameters:
    initial_pose: [1.0, 3.0, 0.0]    # paper (x, y); ours (psi)
    initial_pose_std: [0.001, 0.001, 0.001]   # ours
    process_noise_model: odometry    # ours (table3 = paper: system_noise_var per step)
    motion_discretization: midpoint  # ours (euler = eq. 38 as printed)
    linearization: first_estimates   # ours (issue 17: FEJ-EKF; current = the standard EKF)
    update_iterations: 1             # paper (the EKF update; > 1 = iterated EKF, needs current)
    system_noise_var: [0.0001, 0.0001, 0.00030461741978670857]   # paper Table III (table3)
    odometry_noise_std: [0.002, 0.005]        # ours (= simulator odom_speed/yaw_rate_std)
    model_error_std: [0.0001, 0.00003, 0.00003]  # ours (floor, per sqrt(s): along, cross, yaw)
    observation_noise_var: [0.0001, 0.00030461741978670857]      # paper Table III (read as 2 entries)
    association_gate: 9.21           # ours (chi2 2 dof, 99 %)
    new_landmark_gate: 40.0          # ours (~chi2 2 dof, 1 - 2e-9)
    max_landmarks: 200               # ours
    confirm_sightings: 3             # ours (tentative until sighted 3 times)
    tentative_timeout_scans: 20      # ours (unconfirmed and unseen this long: removed)
    max_detections_per_scan: 64      # ours (the nearest are used; the rest counted)
    max_detections_in_message: 20000 # ours (longer detection arrays are dropped as bad input)
    merge_gate: 9.21                 # ours (chi2 2 dof, 99 %: two landmarks are one)

potential_guidance:
  ros__parameters:
    goal: [7.0, 4.0]                 # paper Table II
    c_s: 0.06                        # paper Table II
    l_s: 0.3                         # paper Table II
    obstacle_c_r: 0.0001             # paper Table II
    obstacle_l_r: 0.5                # paper Table II
    hazard_c_r: 0.3                  # paper Table V
    hazard_l_r: 0.6                  # paper Table V
    sigmoid_gamma: 2.5               # paper Table V
    sigmoid_z_bar: 0.4               # paper Table V
    hazard_initial: [100.0, 100.0]   # paper Table V
    hazard_distance_r_m: 0.3         # ours
    avoidance_mode: region           # ours (origin_free: ours, one point; paper: eqs. 32-33)
    circulation_gain: 1.0            # ours
    circulation: goal_directed       # ours (fixed = side chosen at the onset)
    circulation_cluster_gap_m: 1.45  # ours (issue 17): hazards this close are one obstacle (0 = earlier)
    circulation_cluster_flips: 1     # ours (issue 17): side flips around such an obstacle
    backout_circulation_gain: 2.0    # ours (issue 17): held side's tangent while backing out (0 = earlier)
    default_side: 1                  # ours
    lookahead_norm: euclidean        # ours (per_axis = printed)
    goal_tolerance_m: 0.3            # ours: success radius (truth)
    goal_stop_radius_m: 0.15         # ours: hold when the estimate is this close (0.3 = earlier)
    claim_radius_m: 0.35             # ours (issue 17): 'reached' needs the truth within this at 95 % (0 = paper)
    claim_rule: probability          # ours (issue 17): exact Gaussian mass (radius = d + 95 % radius <= claim_radius_m)
    claim_confidence: 0.99           # ours (issue 17 asks 0.95: 4 false claims in 133 on long worlds)
    claim_min_stop_radius_m: 0.05    # ours (issue 17): drive this close for a certain claim
    claim_stop_sigma_scale: 2.0      # ours (issue 17): hold early only with 2x the sigmas (1 = earlier)
    relocalise_attempts: 1           # ours (issue 17): detours to the nearest landmark (0 = none)
    relocalise_range_m: 1.5          # ours: a detour turns back this close to its landmark
    relocalise_timeout_s: 400.0      # ours: ... or after this long
    goal_capture_radius_m: 1.0       # ours (0 = off)
    capture_goal_scale_m: 1.0        # ours (issue 17): cone rule of the capture's line of sight (0 = earlier)
    approach_speed_floor_mps: 0.04   # ours (0 = eqs. 27-28 as printed; 0.03 = earlier)
    hazard_merge_radius_m: 0.8       # ours
    hazard_point_spacing_m: 0.05     # ours
    hazard_inflation_m: 0.0          # ours
    hazard_max_points: 500           # ours
    hazard_episode_gap_s: 1.0        # ours
    max_speed_mps: 0.0               # ours (0 = no cap)
    reverse_while_detected: true     # ours
    max_map_landmarks: 1000          # ours (longer landmark arrays are dropped)

di_controller:
  ros__parameters:
    mass_kg: 0.480                   # paper Table I
    inertia_kgm2: 0.00594            # paper Table I
    half_gauge_b_m: 0.055            # paper Table I
    lqr_q: [100.0, 100.0]            # paper Table II
    lqr_r: 1.0                       # paper Table II
    max_track_thrust_n: 0.6          # ours
    watchdog_periods: 0              # ours (real time: the launcher sets 3)
