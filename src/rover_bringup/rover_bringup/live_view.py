"""The launcher's side outputs: the marker node and the Foxglove bridge.

``run.attach(attach_live_view)`` is how :class:`rover_bringup.run.graph_run.GraphRun` starts it
when the run is recorded or viewed (``--record``, ``--foxglove``). It adds

* the marker node (:mod:`rover_bringup.markers_node`) with the SLAM node's resolved
  parameters (as ``slam.*``), in-process or as one more child process (supervised, with the
  graph's spawn environment), so the recorded bag holds the same /viz/* scenes a live viewer
  sees;
* with ``--foxglove PORT``, a bridge node in the launcher's process relaying every topic of
  the graph (:class:`rover_bringup.foxglove_bridge.FoxgloveBridge`).

Neither publishes anything the six graph nodes read: the lockstep trajectory is unchanged.

It uses the run's public interface only: ``run.plan`` (the resolved configuration),
``run.context``, ``run.add_node(node)`` and ``run.spawn(name, module, values)``.

Not a core: like the launcher, this module wires rclpy nodes together (it imports rclpy);
the marker logic itself is the pure core :mod:`rover_bringup.markers`.
"""
from __future__ import annotations

import subprocess
from pathlib import Path
from typing import Any, Protocol

from rclpy.context import Context
from rclpy.node import Node
from rclpy.parameter import Parameter

from rover_common import graph


class RunHost(Protocol):
    """What the live view uses of a run (``rover_bringup.run.graph_run.GraphRun``)."""

    plan: Any  # rover_bringup.run.plan.RunPlan: .values, .cfg (scenario, processes, ...)
    context: Context

    def add_node(self, node: Node) -> None:
        """Spin ``node`` with the graph."""

    def spawn(self, name: str, module: str, values: dict[str, Any]) -> Any:
        """Start node ``name`` as a supervised child process."""


def marker_values(run: RunHost) -> dict[str, Any]:
    """Return the marker node's parameter values for this run (typed, checked)."""
    from rover_bringup.markers_node import SLAM_PREFIX, SPECS
    from rover_common.params import resolve
    plan = run.plan
    values: dict[str, Any] = {SLAM_PREFIX + k: v for k, v in plan.values['ekf_slam'].items()}
    scenario = str(Path(plan.cfg.scenario).resolve()) if plan.cfg.scenario else ''
    values[SLAM_PREFIX + 'scenario_file'] = scenario
    values['scenario_file'] = scenario
    values['goal_tolerance_m'] = float(plan.values['potential_guidance']['goal_tolerance_m'])
    # relative: the rover's namespace
    values['ground_truth_topic'] = graph.topic('ground_truth').name
    return resolve(SPECS, values)


class LiveView:
    """The live view of a launcher run: the marker node and the Foxglove bridge."""

    def __init__(self, run: RunHost) -> None:
        import rclpy
        self.markers_node: Any = None
        self.markers_child: subprocess.Popen[bytes] | None = None
        self.bridge: Any = None
        self.bridge_node: Any = None
        cfg = run.plan.cfg
        values = marker_values(run)
        if cfg.processes == 'one':
            from rover_bringup.markers_node import MarkersNode
            self.markers_node = MarkersNode(context=run.context, parameter_overrides=[
                Parameter(k, value=v) for k, v in values.items()])
            run.add_node(self.markers_node)
        else:  # supervised like the graph's nodes, with their environment
            markers = graph.TOOLS['rover_markers']
            self.markers_child = run.spawn(markers.name, markers.module, values)
        if cfg.foxglove_port is not None:
            from rover_bringup.foxglove_bridge import BridgeError, FoxgloveBridge
            from rover_bringup.config import RunError
            self.bridge_node = rclpy.create_node('foxglove_bridge', context=run.context)
            run.add_node(self.bridge_node)
            try:
                self.bridge = FoxgloveBridge(self.bridge_node, port=cfg.foxglove_port)
            except BridgeError as exc:
                raise RunError(str(exc)) from exc
            if not cfg.quiet:
                print(f'[launch] Foxglove WebSocket: ws://127.0.0.1:{self.bridge.port} '
                      f'(Foxglove: Open connection -> Foxglove WebSocket)', flush=True)

    def close(self) -> None:
        """Close the Foxglove bridge (the marker node stops with the graph)."""
        if self.bridge is not None:
            self.bridge.close()
            self.bridge = None


def attach_live_view(run: RunHost) -> LiveView:
    """Start the live view of ``run`` (what its recording and --foxglove need)."""
    return LiveView(run)
