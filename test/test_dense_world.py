"""Dense worlds: more landmarks in view than ``max_detections_per_scan``.

The nearest are used, in the graph and the headless runner alike, with no stall (300
landmarks in view here).
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np

from rover_bringup.config import default_config_path, resolve_all
from rover_bringup.launcher import LaunchConfig, launch
from rover_bringup.runner import run
from rover_slam.stepper import SlamStepper

N_LANDMARKS = 300


def _dense(tmp_path: Path) -> Path:
    rng = np.random.default_rng(7)
    r = 2.5 * np.sqrt(rng.uniform(0.05, 1.0, N_LANDMARKS))  # all within the 3 m range
    a = rng.uniform(-math.pi, math.pi, N_LANDMARKS)
    pts = ', '.join(f'[{1.0 + x:.4f}, {3.0 + y:.4f}]' for x, y in zip(r * np.cos(a),
                                                                      r * np.sin(a)))
    p = tmp_path / 'dense.yaml'
    p.write_text('scenario:\n  name: dense\n  seed: 2\n  duration_s: 0.9\n'
                 '  start: [1.0, 3.0, 0.0]\n  goal: [9.0, 1.0]\n  rough_regions: []\n'
                 f'  landmarks: [{pts}]\n')
    return p


def test_the_nearest_detections_are_used() -> None:
    values = resolve_all(str(default_config_path('params.yaml')), None,
                         {'ekf_slam': {'max_detections_per_scan': 3}})['ekf_slam']
    s = SlamStepper(values)
    scan = [(2.0, 0.1), (0.5, 0.2), (2.0, -0.3), (0.7, 0.4), (1.0, 0.5)]
    assert s.nearest(scan) == [(0.5, 0.2), (0.7, 0.4), (1.0, 0.5)]
    assert (s.truncated_scans, s.detections_truncated) == (1, 2)
    assert s.nearest(scan[:3]) == scan[:3]


def test_300_landmarks_in_view_graph_equals_headless(tmp_path: Path) -> None:
    scenario = _dense(tmp_path)
    params = str(default_config_path('params.yaml'))
    headless = run(resolve_all(params, str(scenario), {}))
    summary, rows = launch(LaunchConfig(params=params, scenario=str(scenario), quiet=True,
                                        wall_timeout_s=600.0))
    assert summary['graph']['end_kind'] == 'duration', summary['graph']['end_reason']
    assert len(rows) == len(headless.rows) == 11
    assert rows == headless.rows  # bit for bit
