"""A short recorded graph run shared by the figure and offline-replay tests (recorded once)."""
from __future__ import annotations

from pathlib import Path

from support.graph_helpers import scenario_text

# 1 m from the start to the centre of a rough disc on the way to the goal: detection ~12 s.
SHORT_SCENARIO = scenario_text(
    name='short_test', seed=3, duration_s=18.0, start=(1.0, 3.0, 0.0),
    rough={'x_m': 2.0, 'y_m': 3.17, 'radius_m': 0.5, 'strength_c_c': 1.5, 'sharpness_l_c': 40.0},
    landmarks=((1.6, 1.9), (2.6, 4.6), (3.6, 2.3)))


def record_short_run(directory: Path) -> Path:
    """Record the short scenario with the graph in one process; returns the bag path."""
    from support.graph_helpers import record_graph_run
    from rover_bringup.config import default_config_path
    from rover_common import graph
    scenario = directory / 'short.yaml'
    scenario.write_text(SHORT_SCENARIO)
    bag = directory / 'run.mcap'
    result = record_graph_run(bag, params=default_config_path('params.yaml'), scenario=scenario,
                              wall_timeout_s=300.0)  # a hang guard
    assert result['finished'] and result['steps'] == 201, result
    assert all(result['counts'][graph.default_name(k)] == 201
               for k in ('slam_pose', 'thrust', 'disturbance'))
    return bag
