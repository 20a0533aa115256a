"""What ``ros2 launch rover_bringup rover.launch.py`` starts, as plain data (no launch import).

The launch file maps each :class:`NodePlan` onto a ``launch_ros.actions.Node``; keeping the
plan here lets it be tested where launch_ros is not installed (it is not on PyPI), and keeps
one source for what the graph is: the graph table (``rover_common.graph.NODES``), the params
file and the scenario, as the launcher reads them.

Arguments, as the launcher's flags: ``scenario`` (a scenario YAML), ``params`` (a params
file), ``namespace`` (the rover's ROS namespace), ``clock`` (``lockstep`` or ``realtime``) and
``record`` (a ``.mcap`` path or a bag directory; empty: no recording).
"""
from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from rover_bringup.config import ROS_BUILTINS
from rover_bringup.run.plan import RECORDER_NODE, WATCHDOG_PERIODS
from rover_common import graph
from rover_common.params import load_params_file, node_params, resolve
from rover_common.names import normalize_namespace, resolve_topic
from rover_common.ros import CLOCK_NAME, CLOCK_TOPIC

CLOCKS = ('lockstep', 'realtime')
# the recorder's node name (it joins the barrier) and the real-time watchdog, as the launcher
REALTIME_WATCHDOG_PERIODS = WATCHDOG_PERIODS


class PlanError(ValueError):
    """A launch argument is invalid (one line, naming the argument)."""


@dataclass(frozen=True)
class NodePlan:
    """One process of the launch: ``package``/``executable`` as ``ros2 run`` names them."""

    package: str
    executable: str
    name: str
    namespace: str
    parameters: dict[str, Any]
    arguments: tuple[str, ...] = ()
    remappings: tuple[tuple[str, str], ...] = ()


def _executable(entry: graph.NodeEntry) -> str:
    # the console script is named after the node (test_ros2_run_layout checks the install)
    return entry.name


def plan(*, params: str, scenario: str = '', namespace: str = '/', clock: str = 'lockstep',
         record: str = '') -> list[NodePlan]:
    """Return the processes of one rover: the six graph nodes, then the recorder if asked.

    Every node gets its section of the params file (checked against its specs, so a typo is
    an error here, before anything starts), the scenario file and, for the simulator, the
    clock mode and ``end_run`` (the simulator ends the run; the launch file shuts down when
    it exits). Raises :class:`PlanError` on a bad argument.
    """
    if clock not in CLOCKS:
        raise PlanError(f'clock: {clock!r} is not one of {", ".join(CLOCKS)}')
    try:
        ns = normalize_namespace(namespace)
    except ValueError as exc:
        raise PlanError(f'namespace: {exc}') from None
    if not Path(params).is_file():
        raise PlanError(f'params: no such file: {params}')
    if scenario and not Path(scenario).is_file():
        raise PlanError(f'scenario: no such file: {scenario}')
    try:
        from_file = load_params_file(params)
    except ValueError as exc:
        raise PlanError(f'params: {exc}') from None
    # rclpy's use_sim_time listens on the absolute /clock; a rover in a namespace has its own
    remap = () if ns == '/' else ((CLOCK_NAME, CLOCK_TOPIC),)
    out: list[NodePlan] = []
    for name, entry in graph.NODES.items():
        values = dict(node_params(from_file, name))
        if scenario:
            values['scenario_file'] = str(Path(scenario).resolve())
        if name == 'simulator':
            values.update(clock_mode=clock, end_run=True)
            if record:
                barrier = _checked(name, entry, values)['start_barrier_nodes']
                values['start_barrier_nodes'] = f'{barrier},{RECORDER_NODE}'
        if name == 'di_controller' and clock == 'realtime':
            values['watchdog_periods'] = REALTIME_WATCHDOG_PERIODS  # as the launcher sets it
        _checked(name, entry, values)  # a bad value fails here, before anything starts
        out.append(NodePlan(entry.package, _executable(entry), name, ns, values,
                            remappings=remap))
    if record:
        # what the six nodes publish (the viewers' topics have no publisher here, and the
        # recorder announces ready only once every named topic is matched)
        topics = [resolve_topic(ns, t.name) for t in graph.TOPICS.values()
                  if t.recorded and graph.publishers_of(t.key)]
        out.append(NodePlan('rover_bringup', 'record', RECORDER_NODE, ns, {},
                            ('--output', str(Path(record).resolve()), '--topics', *topics),
                            remap))
    return out


def _checked(name: str, entry: graph.NodeEntry, values: dict[str, Any]) -> dict[str, Any]:
    """Resolve the node's values; PlanError names the node and the parameter."""
    try:  # rclpy's use_sim_time and the foreign-publisher guard are not the node's specs
        return resolve(entry.param_specs(),
                       {k: v for k, v in values.items() if k not in ROS_BUILTINS})
    except ValueError as exc:
        raise PlanError(f'params: {name}: {exc}') from None
