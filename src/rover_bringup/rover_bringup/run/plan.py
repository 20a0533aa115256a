"""What a run launches, resolved once (files and values only: no node, no process).

A :class:`LaunchConfig` (files, overrides, modes, outputs, limits: what the command line
says) becomes a :class:`RunPlan`: every node's resolved and checked values, the launcher's
per-node overrides, the scenario's goal, dT and duration, and the array limits the monitor
applies. Everything that can be wrong with a configuration is found here, before any
process starts (``RunError``, ``ParamError``, ``ScenarioError``, ``ValueError``).
"""
from __future__ import annotations

import sys
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from rover_bringup.config import NODE_SPECS, RunError, resolve_all, validate_all
from rover_common import graph
from rover_common.intruders import FOREIGN_DEFAULT
from rover_common.names import normalize_namespace
from rover_common.params import defaults_used, load_params_file, node_params, resolve

WATCHDOG_PERIODS = 3  # ours: real time, controller inputs older than this -> zero thrust
STALL_TIMEOUT_S = 5.0  # ours: wall time a step may take before the run counts as stalled
MONITOR_NODE = 'graph_monitor'  # the monitor's node name (in the start barrier)
RECORDER_NODE = 'rover_recorder'  # the launcher's recorder node name (in the start barrier)


@dataclass
class LaunchConfig:
    """What to launch: files, overrides, process and clock mode, outputs, limits."""

    params: str
    scenario: str | None
    processes: str = 'one'
    clock: str = 'lockstep'
    overrides: dict[str, dict[str, Any]] = field(default_factory=dict)
    record: str | None = None
    wall_timeout_s: float = 900.0
    quiet: bool = False
    executor: str = 'events'
    foxglove_port: int | None = None  # live view (rover_bringup.live_view); 0 = any free port
    stall_timeout_s: float = STALL_TIMEOUT_S
    wait_for: tuple[str, ...] = ()  # more nodes step 0 waits for (e.g. a stand-alone recorder)
    namespace: str = '/'  # the rover's ROS namespace: every node, topic and its clock move


@dataclass(frozen=True)
class RunPlan:
    """A launch configuration resolved: what every part of the run needs, checked."""

    cfg: LaunchConfig
    namespace: str  # normalised ('/' or '/rover1')
    values: dict[str, dict[str, Any]]  # every node's resolved values (the headless runner's)
    overrides: dict[str, dict[str, Any]]  # per node, what the launcher passes it (typed)
    dt_s: float  # the control period of the scenario [s]
    duration_s: float  # the scenario's duration [s]
    goal: tuple[float, float]  # the scenario's goal (x, y) [m]
    limits: dict[str, int]  # topic key -> the longest array its readers accept
    first_step_limit_s: float  # wall time step 0 may take (start barrier + stall timeout)
    foreign_modes: dict[str, str] = field(default_factory=dict)  # node -> foreign_publishers

    @property
    def live_view(self) -> bool:
        """Whether the run has a live view (its recording or --foxglove needs the markers)."""
        return bool(self.cfg.record) or self.cfg.foxglove_port is not None


def plan_run(cfg: LaunchConfig) -> RunPlan:
    """Resolve and check ``cfg``; defaults the files leave to the specs are warned about."""
    namespace = normalize_namespace(cfg.namespace)  # ValueError: not a namespace
    unknown = set(cfg.overrides) - set(NODE_SPECS)
    if unknown:
        raise RunError(f'unknown node(s) in overrides: {sorted(unknown)}')
    values = resolve_all(cfg.params, cfg.scenario, cfg.overrides)
    params = load_params_file(cfg.params)
    left = defaults_used(params, NODE_SPECS)
    if left:
        print(f'[launch] params file {cfg.params}: defaults used: {", ".join(left)}',
              file=sys.stderr, flush=True)
    validate_all(values)  # a bad value fails here, before any process starts
    from rover_guidance.settings import apply_scenario as guidance_scenario
    from rover_sim.settings import apply_scenario as sim_scenario, build_sim
    sim_values, scenario = sim_scenario(values['simulator'])
    if scenario is not None and scenario.defaults_used:
        print(f'[launch] scenario {cfg.scenario}: defaults used: '
              f'{", ".join(scenario.defaults_used)}', file=sys.stderr, flush=True)
    sim = build_sim(sim_values)
    overrides = node_overrides(cfg)  # checked here, before anything starts
    startup_s = float(overrides['simulator'].get('startup_timeout_s',
                                                 values['simulator']['startup_timeout_s']))
    goal = tuple(guidance_scenario(values['potential_guidance'])['goal'])
    return RunPlan(cfg=cfg, namespace=namespace, values=values, overrides=overrides,
                   dt_s=sim.dt_s, duration_s=float(sim_values['duration_s']),
                   goal=(float(goal[0]), float(goal[1])), limits=array_limits(values),
                   first_step_limit_s=startup_s + cfg.stall_timeout_s,
                   foreign_modes={n: str(node_params(params, n).get('foreign_publishers',
                                                                    FOREIGN_DEFAULT))
                                  for n in NODE_SPECS})


def node_overrides(cfg: LaunchConfig, *, stats_file: str = '') -> dict[str, dict[str, Any]]:
    """Typed per-node overrides, checked against the specs.

    The --set values, the scenario file, the clock mode, the start barrier, the
    simulator's ``stats_file`` and, in real time, the controller's watchdog.
    """
    # the start barrier: every other node, the monitor and (when recording) the recorder
    barrier = [n for n in NODE_SPECS if n != 'simulator'] + [MONITOR_NODE]
    if cfg.record:
        barrier.append(RECORDER_NODE)
    barrier += [n for n in cfg.wait_for if n not in barrier]
    wanted = {node: dict(values) for node, values in cfg.overrides.items()}
    sim = wanted.setdefault('simulator', {})
    sim['clock_mode'] = cfg.clock
    sim['start_barrier_nodes'] = ','.join(barrier)
    sim['end_run'] = False  # the monitor ends the run and stops every node
    if stats_file:
        sim['stats_file'] = stats_file
    if cfg.clock == 'realtime':  # the controller's safety watchdog (lockstep waits instead)
        wanted.setdefault('di_controller', {}).setdefault('watchdog_periods', WATCHDOG_PERIODS)
    out: dict[str, dict[str, Any]] = {}
    for node, specs in NODE_SPECS.items():
        over = dict(wanted.get(node, {}))
        if cfg.scenario:
            over['scenario_file'] = str(Path(cfg.scenario).resolve())
        typed = resolve(specs, over)
        out[node] = {k: typed[k] for k in over}
    return out


def array_limits(values: Mapping[str, Mapping[str, Any]]) -> dict[str, int]:
    """Topic key -> the longest array its reading nodes accept (their resolved limits).

    A topic with an ``array_limit`` in the graph table is bounded by that parameter of each
    node that reads it (its default when ``values`` lacks the node); the monitor drops
    what they drop.
    """
    out: dict[str, int] = {}
    for key, t in graph.TOPICS.items():
        if t.array_limit is None:
            continue
        limits = [int(values[n][t.array_limit]) if n in values
                  else int(resolve(NODE_SPECS[n], {})[t.array_limit])  # its default
                  for n in graph.readers_of(key)]
        if limits:
            out[key] = min(limits)
    return out
