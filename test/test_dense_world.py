"""Dense worlds: more landmarks in view than ``max_detections_per_scan``.

The nearest are used, in the graph and the headless runner alike, with no stall (300
landmarks in view here).
"""
from __future__ import annotations

from pathlib import Path

from support.processes import dense_scenario

from rover_bringup.config import default_config_path, resolve_all
from rover_bringup.launcher import LaunchConfig, launch
from rover_bringup.runner import run
from rover_slam.stepper import SlamStepper

N_LANDMARKS = 300


def test_the_nearest_detections_are_used() -> None:
    values = resolve_all(str(default_config_path('params.yaml')), None,
                         {'ekf_slam': {'max_detections_per_scan': 3}})['ekf_slam']
    s = SlamStepper(values)
    scan = [(2.0, 0.1), (0.5, 0.2), (2.0, -0.3), (0.7, 0.4), (1.0, 0.5)]
    assert s.nearest(scan) == [(0.5, 0.2), (0.7, 0.4), (1.0, 0.5)]
    assert (s.truncated_scans, s.detections_truncated) == (1, 2)
    assert s.nearest(scan[:3]) == scan[:3]


def test_300_landmarks_in_view_graph_equals_headless(tmp_path: Path) -> None:
    scenario = dense_scenario(tmp_path / 'dense.yaml', N_LANDMARKS, 0.9)
    params = str(default_config_path('params.yaml'))
    headless = run(resolve_all(params, str(scenario), {}))
    summary, rows = launch(LaunchConfig(params=params, scenario=str(scenario), quiet=True,
                                        wall_timeout_s=600.0))
    assert summary['graph']['end_kind'] == 'duration', summary['graph']['end_reason']
    assert len(rows) == len(headless.rows) == 11
    assert rows == headless.rows  # bit for bit
