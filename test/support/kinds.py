"""What kind each test is: the markers core, ros, process (one of them) and slow, in one place.

* ``core``: pure cores and codecs: no rclpy ``Context`` (no DDS), no subprocess (``make
  test-fast`` runs these, but the slow ones);
* ``ros``: rclpy and DDS in this process, no subprocess (``make test-ros``);
* ``process``: starts subprocesses (the launcher, node executables, CLIs, worker pools);
* ``slow``: also on the longest tests: more than about 10 s each on an idle 2-core machine,
  and the closed-loop runs of whole scenarios (a few seconds each), which the fast loop skips.

:data:`MODULES` gives every test module the kind of most of its tests; :data:`TESTS` names the
tests (functions, with all their parameters) of another kind than their module. A test that
uses a fixture of :data:`FIXTURES` is at least of that fixture's kind. test/conftest.py marks
the collected tests from these tables and fails a ``core`` or ``ros`` test that does what its
kind excludes; test/test_kinds.py checks that the tables name every module and only tests that
exist. A new test module goes into :data:`MODULES`.
"""
from __future__ import annotations

KINDS = ('core', 'ros', 'process')

MODULES: dict[str, str] = {
    'test_assembler.py': 'core',
    'test_bad_input.py': 'ros',
    'test_bag_cli.py': 'process',
    'test_bag_dir.py': 'core',
    'test_bag_format.py': 'core',
    'test_bag_hostile.py': 'core',
    'test_bag_player.py': 'ros',
    'test_bag_process.py': 'process',
    'test_bag_record.py': 'ros',
    'test_bag_write_errors.py': 'core',
    'test_campaign.py': 'process',
    'test_causal_order.py': 'core',
    'test_closed_loop.py': 'core',
    'test_config.py': 'core',
    'test_control.py': 'core',
    'test_cores_pure.py': 'process',
    'test_dds.py': 'core',
    'test_domain.py': 'core',
    'test_ekf_slam.py': 'core',
    'test_faults_barrier.py': 'ros',
    'test_faults_config.py': 'core',
    'test_faults_dropouts.py': 'ros',
    'test_faults_inputs.py': 'ros',
    'test_faults_supervision.py': 'process',
    'test_faults_watchdog.py': 'ros',
    'test_figures.py': 'ros',
    'test_foxglove_bridge.py': 'process',
    'test_foxglove_faults.py': 'ros',
    'test_foxglove_layout.py': 'core',
    'test_foxglove_markers.py': 'core',
    'test_graph.py': 'process',
    'test_graph_table.py': 'core',
    'test_guidance.py': 'core',
    'test_headless_stream.py': 'core',
    'test_guidance_region.py': 'core',
    'test_import_graph.py': 'core',
    'test_issue17.py': 'core',
    'test_intruders.py': 'ros',
    'test_kinds.py': 'core',
    'test_launch_file.py': 'core',
    'test_launcher_options.py': 'core',
    'test_log_names.py': 'ros',
    'test_messages.py': 'core',
    'test_namespaces.py': 'ros',
    'test_nodes.py': 'ros',
    'test_observer.py': 'core',
    'test_offline_replay.py': 'ros',
    'test_outputs_ignored.py': 'process',
    'test_readme.py': 'core',
    'test_ros2_run_layout.py': 'process',
    'test_shell_setup.py': 'process',
    'test_slam_map.py': 'core',
    'test_slam_process_noise.py': 'core',
    'test_slam_iterated.py': 'core',
    'test_stats.py': 'core',
    'test_strict_yaml.py': 'core',
    'test_strict_yaml_parsers.py': 'core',
    'test_terrain_dynamics.py': 'core',
    'test_wire.py': 'core',
    'test_dense_world.py': 'ros',
    'test_faults_pauses.py': 'process',
    'test_limits.py': 'core',
    'test_live_replay.py': 'ros',
    'test_supervisor.py': 'core',
    'test_trust_runs.py': 'process',
    'test_two_runs.py': 'process',
    'test_wander.py': 'core',
    'test_worlds_metrics.py': 'core',
}

TESTS: dict[str, str] = {
    'test_issue17.py::test_new_profiles_mini_campaign': 'process',
    'test_causal_order.py::test_stamp_policy_logs_each_message_at_its_stamp_monotone': 'ros',
    'test_causal_order.py::test_recorder_merges_what_the_executor_took_with_the_queues': 'ros',
    ('test_causal_order.py::'
     'test_rover_nodes_keep_as_many_incomplete_steps_as_a_subscription_keeps'): 'ros',
    'test_bad_input.py::test_far_future_stamp_does_not_poison_the_observer_sequencer': 'core',
    'test_bag_dir.py::test_info_cli_on_directory_and_file': 'process',
    'test_bag_dir.py::test_recorded_graph_directory': 'ros',
    'test_bag_format.py::test_cli_reports_bad_bags_in_one_line': 'process',
    'test_bag_hostile.py::test_verify_checks_record_lengths': 'process',
    'test_bag_hostile.py::test_cli_on_a_bomb_is_one_line': 'process',
    'test_bag_hostile.py::test_metadata_may_only_name_files_inside_the_bag': 'process',
    'test_bag_write_errors.py::test_unwritable_directory': 'process',
    'test_bag_write_errors.py::test_real_file_size_limit': 'process',
    'test_bag_write_errors.py::test_recorder_on_a_full_disk': 'ros',
    'test_bag_write_errors.py::test_recorder_that_cannot_start_raises_one_line_and_leaves_nothing':
        'ros',
    'test_campaign.py::test_cli_errors_are_one_line': 'core',
    'test_campaign.py::test_scenarios_dir_errors_name_the_file': 'core',
    'test_campaign.py::test_report_lists_every_run_that_misses_a_target_with_what_it_missed':
        'core',
    'test_campaign.py::test_report_plots_exist_with_integer_count_axes': 'core',
    'test_campaign.py::test_report_shows_the_success_the_filter_predicts_beside_the_measured':
        'core',
    'test_ekf_slam.py::test_core_imports_neither_rclpy_nor_filterpy': 'process',
    'test_faults_barrier.py::test_parse_names': 'core',
    'test_faults_dropouts.py::test_in_dropout_is_half_open': 'core',
    'test_faults_dropouts.py::test_an_odometry_gap_does_not_make_the_observer_diverge': 'core',
    'test_faults_supervision.py::test_a_crashing_callback_in_one_process_ends_the_run_as_a_dead_node':
        'ros',
    'test_faults_watchdog.py::test_the_launcher_turns_the_watchdog_on_in_real_time_only': 'core',
    'test_figures.py::test_cli_prints_paths_and_writes_beside_the_bag': 'process',
    'test_figures.py::test_cli_error_in_a_fresh_process_has_no_traceback': 'process',
    'test_figures.py::test_bag_metadata_api': 'core',
    'test_figures.py::test_legends_name_every_detection_onset': 'core',
    'test_foxglove_bridge.py::test_bridge_relays_the_published_cdr_bytes': 'ros',
    'test_foxglove_bridge.py::test_bridge_refuses_a_busy_port': 'ros',
    'test_foxglove_markers.py::test_marker_core_does_not_import_rclpy': 'process',
    'test_foxglove_faults.py::test_sigint_always_ends_a_stuck_stop': 'process',
    'test_foxglove_faults.py::test_the_last_sigint_during_the_bag_close_exits_once_the_bag_is_closed':
        'process',
    'test_foxglove_markers.py::test_marker_node_draws_ellipses_only_while_its_ekf_copy_agrees':
        'ros',
    'test_graph.py::test_headless_detects': 'core',
    'test_graph.py::test_one_process_graph_detects_with_consecutive_stamps': 'ros',
    'test_intruders.py::test_foreign_publishers_of_the_thrust': 'core',
    'test_intruders.py::test_refusing_readers_are_the_readers_of_the_topic_in_refuse_mode': 'core',
    'test_launch_file.py::test_launch_file_runs_the_paper_scenario_to_the_goal': 'process',
    'test_launcher_options.py::test_clock_mode_and_overrides_reach_the_nodes': 'process',
    'test_launcher_options.py::test_multi_process_recording_loses_nothing': 'process',
    'test_launcher_options.py::test_the_launcher_ends_on_no_progress_on_the_step_the_headless_runner_does':
        'ros',
    'test_namespaces.py::test_namespace_helpers': 'core',
    'test_namespaces.py::test_namespaced_rover_many_processes_cli': 'process',
    'test_nodes.py::test_invalid_parameter_process_exits_with_message': 'process',
    'test_offline_replay.py::test_cli_in_a_fresh_process': 'process',
    'test_wire.py::test_no_ros_imports': 'process',
}

# Fixtures (of test/conftest.py) that need more than a core test may do.
FIXTURES: dict[str, str] = {
    'run_bag': 'ros',  # records a short graph run in this process
    'fixed_campaign': 'process',  # test_campaign.py: a campaign in a pool of 2 processes
}

SLOW: frozenset[str] = frozenset({
    'test_wander.py::test_goalside_world_162_ends_as_no_progress',
    'test_wander.py::test_goalside_world_162_reaches_the_goal_round_the_two_discs',
    'test_wander.py::test_goalside_world_24_of_seed_29_reaches_the_goal_in_time',
    'test_issue17.py::test_new_profiles_mini_campaign',
    'test_dense_world.py::test_300_landmarks_in_view_graph_equals_headless',
    'test_faults_pauses.py::test_a_paused_node_in_real_time_does_not_end_the_run',
    'test_faults_pauses.py::test_the_wall_timeout_ends_a_run_in_every_executor_and_mode',
    'test_trust_runs.py::test_a_full_disk_during_recording_ends_the_run_with_its_own_code',
    'test_trust_runs.py::test_a_realtime_run_reports_an_intruder_and_goes_on',
    'test_trust_runs.py::test_a_realtime_run_refusing_an_intruder_ends_as_foreign',
    'test_two_runs.py::test_two_lockstep_runs_at_once_get_two_domains_and_equal_results',
    'test_bag_dir.py::test_recorded_graph_directory',
    'test_bag_hostile.py::test_many_tiny_messages_are_streamed_not_held',
    'test_campaign.py::test_cli_writes_scenarios_rows_report_and_reruns',
    'test_campaign.py::test_fixed_seed_campaign_slam_is_consistent_without_duplicates',
    'test_campaign.py::test_fixed_seed_campaign_succeeds_by_truth',
    'test_campaign.py::test_rows_identical_across_jobs_and_engines',
    'test_closed_loop.py::test_different_seeds_differ',
    'test_closed_loop.py::test_origin_free_detects_avoids_and_reaches_goal',
    'test_closed_loop.py::test_paper_form_drives_through_the_region',
    'test_closed_loop.py::test_same_seed_gives_identical_rows',
    'test_ekf_slam.py::test_monte_carlo_pose_nees_is_consistent',
    'test_faults_supervision.py::test_a_killed_node_ends_the_run_named_and_the_bag_keeps_every_topic',
    'test_faults_supervision.py::test_a_stalled_node_ends_the_run_within_the_stall_timeout',
    'test_faults_supervision.py::test_children_die_with_a_sigkilled_launcher',
    'test_figures.py::test_cli_prints_paths_and_writes_beside_the_bag',
    'test_foxglove_bridge.py::test_launcher_live_view_and_recorded_scene',
    'test_graph.py::test_launcher_cli_stops_on_sigint',
    'test_graph.py::test_many_process_graph_detects_with_consecutive_stamps',
    'test_graph.py::test_many_process_run_leaves_no_child',
    'test_graph.py::test_same_trajectory_one_process_many_processes_headless',
    'test_launcher_options.py::test_multi_process_recording_loses_nothing',
    'test_namespaces.py::test_namespaced_rover_many_processes_cli',
    'test_ros2_run_layout.py::test_six_nodes_by_hand_run_to_the_goal_as_headless',
    'test_slam_process_noise.py::test_monte_carlo_default_filter_is_consistent_on_its_own_model',
})


def kind_of(module: str, function: str) -> str:
    """Return the kind of test ``function`` of test module ``module`` (a file name)."""
    return TESTS.get(f'{module}::{function}', MODULES[module])


def is_slow(module: str, function: str) -> bool:
    """Return whether the test is one of the longest."""
    return f'{module}::{function}' in SLOW
