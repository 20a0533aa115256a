"""The launcher's side outputs: the marker node and the Foxglove bridge.

``attach_live_view(run)`` is called by :class:`rover_bringup.launcher.GraphRun` when the run
is recorded or viewed (``--record``, ``--foxglove``). It adds

* the marker node (:mod:`rover_bringup.markers_node`) with the SLAM node's resolved
  parameters (as ``slam.*``), in-process or as one more child process, so the recorded bag
  holds the same /viz/* scenes a live viewer sees;
* with ``--foxglove PORT``, a bridge node in the launcher's process relaying every topic of
  the graph (:class:`rover_bringup.foxglove_bridge.FoxgloveBridge`).

Neither publishes anything the six graph nodes read: the lockstep trajectory is unchanged.

Not a core: like the launcher, this module wires rclpy nodes together (it imports rclpy);
the marker logic itself is the pure core :mod:`rover_bringup.markers`.
"""
from __future__ import annotations

import os
import subprocess
from pathlib import Path
from typing import Any

from rclpy.parameter import Parameter

from rover_common import graph


def marker_values(run: Any) -> dict[str, Any]:
    """Return the marker node's parameter values for this run (typed, checked)."""
    from rover_bringup.markers_node import SLAM_PREFIX, SPECS
    from rover_common.params import resolve
    cfg = run.cfg
    values: dict[str, Any] = {SLAM_PREFIX + k: v for k, v in run.values['ekf_slam'].items()}
    scenario = str(Path(cfg.scenario).resolve()) if cfg.scenario else ''
    values[SLAM_PREFIX + 'scenario_file'] = scenario
    values['scenario_file'] = scenario
    values['goal_tolerance_m'] = float(run.values['potential_guidance']['goal_tolerance_m'])
    # relative: the rover's namespace
    values['ground_truth_topic'] = graph.topic('ground_truth').name
    return resolve(SPECS, values)


class LiveView:
    """The live view of a launcher run: the marker node and the Foxglove bridge."""

    def __init__(self, run: Any) -> None:
        import rclpy
        self.markers_node: Any = None
        self.markers_child: subprocess.Popen[bytes] | None = None
        self.bridge: Any = None
        self.bridge_node: Any = None
        values = marker_values(run)
        if run.cfg.processes == 'one':
            from rover_bringup.markers_node import MarkersNode
            self.markers_node = MarkersNode(context=run.context, parameter_overrides=[
                Parameter(k, value=v) for k, v in values.items()])
            run.nodes.append(self.markers_node)
        else:
            markers = graph.TOOLS['rover_markers']
            cmd = run.child_command(markers.module, markers.name, values)
            from rover_common.ros import PARENT_PID_ENV
            env = {**os.environ, PARENT_PID_ENV: str(os.getpid())}  # dies with the launcher
            self.markers_child = subprocess.Popen(cmd, env=env, start_new_session=True)
            run.children.append(self.markers_child)
            run.child_names.append(markers.name)  # supervised like the graph's nodes
        port = getattr(run.cfg, 'foxglove_port', None)
        if port is not None:
            from rover_bringup.foxglove_bridge import BridgeError, FoxgloveBridge
            from rover_bringup.config import RunError
            self.bridge_node = rclpy.create_node('foxglove_bridge', context=run.context)
            run.nodes.append(self.bridge_node)
            try:
                self.bridge = FoxgloveBridge(self.bridge_node, port=port)
            except BridgeError as exc:
                raise RunError(str(exc)) from exc
            if not run.cfg.quiet:
                print(f'[launch] Foxglove WebSocket: ws://127.0.0.1:{self.bridge.port} '
                      f'(Foxglove: Open connection -> Foxglove WebSocket)', flush=True)

    def close(self) -> None:
        """Close the Foxglove bridge (the marker node stops with the graph)."""
        if self.bridge is not None:
            self.bridge.close()
            self.bridge = None


def attach_live_view(run: Any) -> LiveView:
    """Start the live view of ``run`` (what its recording and --foxglove need)."""
    return LiveView(run)
