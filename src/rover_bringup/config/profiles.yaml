# Named parameter profiles: each is a set of node.param overrides on top of params.yaml,
# selected with `--profile NAME` (campaign, headless runner, launcher). Our choices are the
# defaults (params.yaml); these profiles bring back the paper's printed choices, one part at a
# time or all together. Later profiles and --set win over earlier ones.
paper_avoidance:          # eqs. (32)-(33) as printed: one moving potential divided by f
  potential_guidance:
    avoidance_mode: paper
paper_guidance:           # the whole guidance as printed (eqs. 21-28, 32-36), no capture aids
  potential_guidance:
    avoidance_mode: paper
    lookahead_norm: per_axis
    circulation: fixed
    goal_stop_radius_m: 0.3
    goal_capture_radius_m: 0.0
    approach_speed_floor_mps: 0.0
    claim_radius_m: 0.0
    relocalise_attempts: 0
point_hazards:            # landed main before issue 8: one origin-free point per detection
  potential_guidance:     # (and no goal claim by the covariance: issue 17 came later)
    avoidance_mode: origin_free
    circulation: fixed
    goal_stop_radius_m: 0.3
    goal_capture_radius_m: 0.0
    approach_speed_floor_mps: 0.0
    claim_radius_m: 0.0
    relocalise_attempts: 0
table3_noise:             # Table III's fixed system noise per step instead of ours (rest ours)
  ekf_slam:
    process_noise_model: table3
paper_slam:               # the EKF-SLAM as printed (eq. 38 Euler, Table III noise) and our
  ekf_slam:               # earlier association (gate 13.82, no confirmation, no merge)
    process_noise_model: table3
    motion_discretization: euler
    linearization: current
    new_landmark_gate: 13.82
    confirm_sightings: 1
    merge_gate: 0.0
paper:                    # every printed choice of the paper at once
  potential_guidance:
    avoidance_mode: paper
    lookahead_norm: per_axis
    circulation: fixed
    goal_stop_radius_m: 0.3
    goal_capture_radius_m: 0.0
    approach_speed_floor_mps: 0.0
    claim_radius_m: 0.0
    relocalise_attempts: 0
  ekf_slam:
    process_noise_model: table3
    motion_discretization: euler
    linearization: current
    new_landmark_gate: 13.82
    confirm_sightings: 1
    merge_gate: 0.0
before_issue17:           # main before issue 17: no cone rule, claim by the estimate, no end
  potential_guidance:     # for want of progress, the standard EKF's Jacobians, floor 0.03
    capture_goal_scale_m: 0.0
    approach_speed_floor_mps: 0.03
    circulation_cluster_gap_m: 0.0
    claim_radius_m: 0.0
    relocalise_attempts: 0
  simulator:
    no_progress_s: 0.0
  ekf_slam:
    linearization: current
