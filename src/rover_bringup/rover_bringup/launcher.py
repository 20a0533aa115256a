"""Launcher: the whole rover graph in one process (one executor) or as one process per node.

    python -m rover_bringup.launcher [--processes one|many] [--clock lockstep|realtime]
        [--params P] [--scenario S] [--set node.param=value ...] [--record bags/run.mcap|DIR]
        [--foxglove [PORT]] [--json out.json] [--trajectory out.csv] [--wall-timeout 900]
        [--namespace /rover1 | --rover /rover1=scenario_a.yaml --rover /rover2=scenario_b.yaml]

Namespaces (issue 10): every node uses relative topic names, so ``--namespace /rover1`` moves
the whole rover -- nodes, topics, start barrier and its clock (/rover1/clock; use_sim_time
follows it through ``-r /clock:=clock``). ``--rover NS=SCENARIO`` (repeatable) runs several
rovers at once on one domain, each a run of its own (monitor, recorder, summary, JSON), its
output paths suffixed with the namespace (bags/run.mcap -> bags/run_rover1.mcap); the exit
code is the largest of theirs.

The launcher adds a monitor node that matches every step's messages by exact stamp into the
same trajectory rows the headless runner produces, prints progress, and ends the run on
goal (plus the same 2 s settle as the headless runner), on the scenario's duration, on the
wall timeout, or on Ctrl-C. Child processes get SIGINT, then SIGTERM, then SIGKILL, a few
seconds apart; none is left behind. The summary (and JSON) is the headless runner's.

Supervision: a child that dies ends the run at once (named, with its exit code or signal);
a step that does not complete within ``--stall-timeout`` seconds of wall time ends it too
(the missing topics are named). Children die with the launcher even when it is SIGKILLed
(``PR_SET_PDEATHSIG``, rover_common.ros.die_with_parent). Step 0 waits for the start
barrier: every node, the monitor and the recorder matched on all their topics.

Exit codes (EXIT_CODES): 0 goal reached, 1 duration reached without the goal, 2 bad
configuration or usage, 3 a node died, 4 the graph stalled, 5 wall timeout,
130 interrupted by SIGINT (Ctrl-C), 143 interrupted by SIGTERM.
"""
from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import signal
import subprocess
import tempfile
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, Sequence

import rclpy
import yaml
from rclpy.context import Context
from rclpy.signals import SignalHandlerOptions
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.task import Future

from rover_bringup.config import (NODE_SPECS, RunError, default_config_path,
                                  resolve_all, validate_all)
from rover_bringup.runner import format_summary, row_from_values, write_trajectory
from rover_bringup.dds import discovery_env, use_fast_discovery
from rover_bringup.metrics import scoring_context, summarize
from rover_bringup.profiles import overrides_from_args
from rover_common import codec, graph, messages
from rover_common.params import ParamError, defaults_used, load_params_file, resolve
from rosgraph_msgs.msg import Clock
from rover_common.ros import (CLOCK_REMAP_ARGS, CLOCK_SUB_QOS, CLOCK_TOPIC, MAX_CLOCK_JUMP_NS,
                              PARENT_PID_ENV, STEP_SUB_QOS, ReadyAnnouncer, all_matched,
                              make_executor, message_class, normalize_namespace,
                              resolve_topic)
from rover_common.run_end import EXIT_CODES, RunEnd
from rover_common.scenario import ScenarioError
from rover_sim.settings import apply_scenario as sim_apply_scenario, build_sim

# The simulator's topics (default-namespace names; a namespaced rover: resolve_topic(ns, ...)).
SIM_TOPICS = tuple(graph.default_name(k) for k in graph.NODES['simulator'].outputs)
# What the monitor assembles per step: graph key -> its ROS message class.
MONITOR_TOPICS = {k: message_class(graph.topic(k).type) for k in graph.MONITOR_INPUTS}



# How a run ended -> the launcher's exit code (README: "Exit codes").
WATCHDOG_PERIODS = 3  # ours: real time, controller inputs older than this -> zero thrust
STALL_TIMEOUT_S = 5.0  # ours: wall time a step may take before the run counts as stalled


def describe_exit(returncode: int) -> str:
    """'exit code 1' or 'killed by SIGKILL' for a Popen return code."""
    if returncode < 0:
        try:
            return f'killed by {signal.Signals(-returncode).name}'
        except ValueError:
            return f'killed by signal {-returncode}'
    return f'exit code {returncode}'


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


class MonitorNode(Node):
    """Assembles per-step rows from the graph's topics; decides when the run is over.

    The run ends as the headless runner ends it (``rover_common.run_end.RunEnd``): the goal
    plus the settle time, or the scenario's duration. ``limits`` are the array limits of
    :func:`array_limits` (an array longer than its readers accept is dropped here too).
    """

    def __init__(self, *, context: Context, duration_s: float, dt_s: float,
                 goal: tuple[float, float], limits: Mapping[str, int] | None = None,
                 progress_every_s: float = 20.0, quiet: bool = False) -> None:
        super().__init__('graph_monitor', context=context)
        # A passive observer cannot rely on causality (messages of step k+1 may arrive before
        # the last one of step k across processes), so steps are assembled in stamp order and
        # none is dropped while it is incomplete.
        self.step_ns = codec.step_time_ns(1, dt_s)
        self.end = RunEnd(duration_s, dt_s)
        self.pending: dict[int, dict[str, Any]] = {}
        self.next_ns = 0
        self.lost_steps = 0
        self.done_future = Future()
        self.steps: list[tuple[int, dict[str, Any]]] = []  # complete steps' values
        self.refused: dict[str, int] = {}  # messages the topic's codec refused
        self._rows: list[dict[str, float]] = []
        self._was_detected = False
        self.goal = goal
        self.done_reason: str | None = None
        self.detections = 0
        self.progress_every_s = progress_every_s
        self._next_progress = 0.0
        self.quiet = quiet
        self.wall0 = time.monotonic()
        # the names this rover's topics have in its namespace (relative names, resolved)
        self.names = {k: resolve_topic(self.get_namespace(), graph.topic(k).name)
                      for k in MONITOR_TOPICS}
        self.counts: dict[str, int] = {self.names[k]: 0 for k in MONITOR_TOPICS}
        self.clock_name = resolve_topic(self.get_namespace(), CLOCK_TOPIC)
        self.last_progress = time.monotonic()  # wall time of the last completed step
        self.clock_ns: int | None = None
        self.early: dict[int, set[str]] = {}
        limits = dict(array_limits({}) if limits is None else limits)
        for key, typ in MONITOR_TOPICS.items():
            self.create_subscription(typ, graph.topic(key).name,
                                     self._make_cb(key, limits.get(key)), STEP_SUB_QOS, raw=True)
        self.create_subscription(Clock, CLOCK_TOPIC, self._on_clock, CLOCK_SUB_QOS, raw=True)
        self.ready = ReadyAnnouncer(self, self.get_name(), lambda: all_matched(self.subscriptions))

    @property
    def goal_t(self) -> float | None:
        """When the goal was first reached [s] (None before)."""
        return self.end.goal_time_s

    def missing_topics(self) -> list[str]:
        """Topics the next step still waits for."""
        group = self.pending.get(self.next_ns, {})
        return [self.names[k] for k in MONITOR_TOPICS if k not in group]

    def _make_cb(self, key: str, limit: int | None) -> Any:
        # Serialized subscriptions decoded with the topic's codec (rover_common.messages), as
        # the nodes decode them: what a node would drop as bad input is dropped here too and
        # counted in ``refused``; rows are built from the values the nodes used.
        name = self.names[key]
        decode = messages.CODECS[key].decode

        def cb(data: bytes) -> None:
            self.counts[name] += 1
            try:
                t_ns, value = decode(data)
            except messages.BadMessage:
                self.refused[name] = self.refused.get(name, 0) + 1
                return
            if t_ns < self.next_ns:
                return  # a step already assembled (duplicate or replayed history)
            if limit is not None and len(value) > limit:
                self.refused[name] = self.refused.get(name, 0) + 1
                return  # dropped by the nodes that read it too
            group = self.pending.setdefault(t_ns, {})
            early = self.early.setdefault(t_ns, set())
            if key in group and key not in early:
                return  # keep the first message that came in its step's time
            # A message stamped ahead of /clock is not (yet) its step's: it is kept only
            # until one comes in time (a future-stamped fake must not replace the real one).
            group[key] = value
            if self.clock_ns is not None and t_ns > self.clock_ns:
                early.add(key)
            else:
                early.discard(key)
            self._advance()
        return cb

    def _on_clock(self, data: bytes) -> None:
        # as the nodes take it (RoverNode._on_clock): decoded by its codec, a jump ignored
        try:
            t = messages.CODECS['clock'].decode(data)[0]
        except messages.BadMessage:
            self.refused[self.clock_name] = self.refused.get(self.clock_name, 0) + 1
            return
        if self.clock_ns is not None and t > self.clock_ns + MAX_CLOCK_JUMP_NS:
            self.refused[self.clock_name] = self.refused.get(self.clock_name, 0) + 1
            return
        self.clock_ns = t if self.clock_ns is None else max(self.clock_ns, t)
        self._advance()

    def _complete(self, t_ns: int) -> bool:
        if len(self.pending.get(t_ns, ())) != len(MONITOR_TOPICS):
            return False
        # an entry that came early is final once the clock has moved past its step
        return not self.early.get(t_ns) or (self.clock_ns is not None and self.clock_ns > t_ns)

    def _advance(self) -> None:
        while self._complete(self.next_ns) or self._skip_stuck():
            group = self.pending.pop(self.next_ns, None)
            self.early.pop(self.next_ns, None)
            if group is not None:
                self._step_done(self.next_ns, group)
            self.next_ns += self.step_ns
            self.last_progress = time.monotonic()

    def _step_done(self, t_ns: int, group: dict[str, Any]) -> None:
        """Take one complete step: its row, detection onsets, progress, the end rule."""
        if self.done_reason is not None:
            return
        self.steps.append((t_ns, group))
        t = t_ns * 1e-9
        detected = group['rough_terrain'].detected
        if detected and not self._was_detected:
            self.detections += 1
        self._was_detected = detected
        if not self.quiet and t >= self._next_progress:
            self._next_progress = t + self.progress_every_s
            truth = group['ground_truth']
            dist = math.hypot(truth.x_m - self.goal[0], truth.y_m - self.goal[1])
            wall = time.monotonic() - self.wall0
            print(f'[launch] sim t={t:7.2f} s  distance to goal {dist:5.2f} m  '
                  f'detections {self.detections}'
                  f'  ({t / wall if wall > 0 else 0:.0f}x real time)', flush=True)
        self.done_reason = self.end.update(t_ns, group['velocity'].hold)
        if self.done_reason is not None and not self.done_future.done():
            self.done_future.set_result(self.done_reason)

    @property
    def rows(self) -> list[dict[str, float]]:
        """Trajectory rows (the headless runner's), built on first use after the run."""
        while len(self._rows) < len(self.steps):
            t_ns, g = self.steps[len(self._rows)]
            self._rows.append(row_from_values(
                t_ns, truth=g['ground_truth'], twist=g['ground_truth_twist'],
                pose=g['slam_pose'], disturbance=g['disturbance'], rough=g['rough_terrain'],
                setpoint=g['setpoint'], velocity=g['velocity'], thrust=g['thrust'],
                landmarks=len(g['slam_landmarks'])))
        return self._rows

    def _skip_stuck(self) -> bool:
        """Give up on an incomplete step once 500 later steps are complete (it was lost)."""
        complete = sum(1 for g in self.pending.values() if len(g) == len(MONITOR_TOPICS))
        if self.next_ns in self.pending and complete >= 500:
            self.lost_steps += 1
            self.pending.pop(self.next_ns)
            self.early.pop(self.next_ns, None)
            return True
        return False


def _format_ros_value(v: Any) -> str:
    if isinstance(v, bool):
        return 'true' if v else 'false'
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return '[' + ', '.join(_format_ros_value(x) for x in v) + ']'
    return str(v)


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


def node_overrides(cfg: LaunchConfig, *, stats_file: str = '') -> dict[str, dict[str, Any]]:
    """Typed per-node overrides, checked against the specs.

    The --set values, the scenario file, the clock mode, the start barrier, the
    simulator's ``stats_file`` and, in real time, the controller's watchdog.
    """
    # the start barrier: every other node, the monitor and (when recording) the recorder
    barrier = [n for n in NODE_SPECS if n != 'simulator'] + ['graph_monitor']
    if cfg.record:
        barrier.append('rover_recorder')
    barrier += [n for n in cfg.wait_for if n not in barrier]
    wanted = {node: dict(values) for node, values in cfg.overrides.items()}
    sim = wanted.setdefault('simulator', {})
    sim.update(clock_mode=cfg.clock, start_barrier_nodes=','.join(barrier), end_run=False)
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


class GraphRun:
    """Starts the graph, spins until done, stops everything."""

    def __init__(self, cfg: LaunchConfig) -> None:
        self.cfg = cfg
        self.namespace = normalize_namespace(cfg.namespace)  # ValueError: not a namespace
        unknown = set(cfg.overrides) - set(NODE_SPECS)
        if unknown:
            raise RunError(f'unknown node(s) in overrides: {sorted(unknown)}')
        self.values = resolve_all(cfg.params, cfg.scenario, cfg.overrides)
        left = defaults_used(load_params_file(cfg.params), NODE_SPECS)
        if left:
            print(f'[launch] params file {cfg.params}: defaults used: {", ".join(left)}',
                  file=sys.stderr, flush=True)
        validate_all(self.values)  # a bad value fails here, before any process starts
        sim_v, self.scenario = sim_apply_scenario(self.values['simulator'])
        if self.scenario is not None and self.scenario.defaults_used:
            used = ', '.join(self.scenario.defaults_used)
            print(f'[launch] scenario {cfg.scenario}: defaults used: {used}', file=sys.stderr,
                  flush=True)
        self.sim_core = build_sim(sim_v)
        self.sim_values = sim_v
        self.overrides = node_overrides(cfg)  # checked here, before anything starts
        self.context = Context()
        self.nodes: list[Node] = []
        self.children: list[subprocess.Popen[bytes]] = []
        self.child_names: list[str] = []
        self.end_kind: str | None = None
        self.failure: dict[str, Any] | None = None
        self.recorder: Any = None
        self.graph_nodes: dict[str, Any] = {}  # one process: graph name -> node
        self.published_steps: int | None = None
        self.interrupted = False
        self.stop_signal: list[int] = []
        self.tmpdir: str | None = None
        self.final_sim_stats: dict[str, Any] | None = None
        self.live_view: Any = None
        self.stop_s: float | None = None

    # -- start --------------------------------------------------------------------------
    def start(self) -> None:
        """Start the monitor, the recorder, the nodes (here or as children), the live view."""
        # rclpy's signal handlers off: SIGINT/SIGTERM only set a flag (see launch()); a
        # KeyboardInterrupt raised inside a native executor callback would not unwind cleanly.
        # named by pid: a SIGKILLed launcher's can be found (bench/faults.py)
        self.tmpdir = tempfile.mkdtemp(prefix=f'rover_launch_{os.getpid()}_')
        self.stats_file = os.path.join(self.tmpdir, 'simulator_stats.json')
        self.overrides = node_overrides(self.cfg, stats_file=self.stats_file)
        # A namespace moves every node of this context (`-r __ns:=NS`), and the use_sim_time
        # clock follows the rover's own clock topic (`-r /clock:=clock` -> NS/clock). The
        # params file's node sections ('simulator:') match only '/simulator', so a
        # namespaced copy ('/rover1/simulator:') is written.
        self.ros_args: list[str] = []
        self.params_file = str(self.cfg.params)
        if self.namespace != '/':
            self.ros_args = ['-r', f'__ns:={self.namespace}', *CLOCK_REMAP_ARGS]
            self.params_file = self.namespaced_params_file('graph')
        rclpy.init(context=self.context,
                   args=['--ros-args', '--params-file', self.params_file, *self.ros_args],
                   signal_handler_options=SignalHandlerOptions.NO)
        g = self.values['potential_guidance']
        from rover_guidance.settings import apply_scenario as g_apply
        goal = tuple(g_apply(g)['goal'])
        self.monitor = MonitorNode(context=self.context, duration_s=self.sim_values['duration_s'],
                                   dt_s=self.sim_core.dt_s, goal=goal,  # type: ignore[arg-type]
                                   limits=array_limits(self.values), quiet=self.cfg.quiet)
        self.nodes.append(self.monitor)
        if self.cfg.record:
            from rover_bringup.recording import start_recorder
            self.recorder = start_recorder(context=self.context, path=self.cfg.record,
                                           namespace=self.namespace)
            self.recorder.add_run_context(
                params_yaml=Path(self.cfg.params).read_text(),
                scenario_yaml=Path(self.cfg.scenario).read_text() if self.cfg.scenario else '',
                overrides_yaml=yaml.safe_dump({n: dict(v) for n, v in self.cfg.overrides.items()}))
            # joins the start barrier once every graph topic is matched to its publisher
            self.recorder_ready = ReadyAnnouncer(self.recorder.node, self.recorder.node.get_name(),
                                                 lambda: not self.recorder.recorder.unmatched())
            # Own thread and SingleThreadedExecutor: the recorder's callbacks take the message
            # info (receive time), which this rclpy's EventsExecutor cannot deliver.
            self.recorder.recorder.spin_in_background()
        if self.cfg.processes == 'one':
            for name, entry in graph.NODES.items():
                params = [Parameter(k, value=v) for k, v in self.overrides[name].items()]
                node = entry.node_class()(context=self.context, parameter_overrides=params)
                self.graph_nodes[name] = node
                self.nodes.append(node)
        else:
            for name, entry in graph.NODES.items():
                cmd = self.child_command(entry.module, name, self.overrides[name])
                env = {**os.environ, **discovery_env(),  # the discovery profile (dds.py)
                       PARENT_PID_ENV: str(os.getpid())}  # die with the launcher
                self.children.append(subprocess.Popen(cmd, env=env, start_new_session=True))
                self.child_names.append(name)
        if self.cfg.record or self.cfg.foxglove_port is not None:
            # markers (+ bridge): side outputs
            from rover_bringup.live_view import attach_live_view
            self.live_view = attach_live_view(self)
        if self.cfg.executor == 'events':
            self.executor = make_executor(self.context)
        else:
            from rclpy.executors import SingleThreadedExecutor
            self.executor = SingleThreadedExecutor(context=self.context)
        for n in self.nodes:
            self.executor.add_node(n)

    def namespaced_params_file(self, tag: str,
                               extra: Mapping[str, Mapping[str, Any]] | None = None) -> str:
        """Return the params file with its node sections qualified by the namespace.

        'simulator:' -> '/rover1/simulator:' ('/**' kept), ``extra`` values merged into their
        node's section.
        """
        data = yaml.safe_load(Path(self.cfg.params).read_text()) or {}
        out: dict[str, Any] = {}
        for key, section in data.items():
            out[key if str(key).startswith('/') else f'{self.namespace}/{key}'] = section
        for node, values in (extra or {}).items():
            section = out.setdefault(f'{self.namespace}/{node}', {})
            params = section.setdefault('ros__parameters', {})
            params.update({k: list(v) if isinstance(v, tuple) else v for k, v in values.items()})
        assert self.tmpdir is not None
        path = os.path.join(self.tmpdir, f'params_{tag}.yaml')
        Path(path).write_text(yaml.safe_dump(out, sort_keys=False))
        return path

    def child_command(self, module: str, name: str, values: Mapping[str, Any]) -> list[str]:
        """Return the command line of the child process running node ``name`` with ``values``."""
        cmd = [sys.executable, '-m', module, '--ros-args']
        if self.namespace == '/':
            cmd += ['--params-file', str(self.cfg.params)]
            for k, v in values.items():
                # node-qualified: a bare `-p k:=v` is a /** wildcard and would lose to the
                # node's own section of the params file
                cmd += ['-p', f'{name}:{k}:={_format_ros_value(v)}']
        else:  # `-p node:k:=v` matches only '/node': the values go into the namespaced file
            cmd += ['--params-file', self.namespaced_params_file(name, {name: values})]
        return cmd + self.ros_args

    @property
    def sim_node(self) -> Any:
        """The simulator node when it runs in this process, else None."""
        return self.graph_nodes.get('simulator')

    def published_counts(self) -> dict[str, int]:
        """One process: the messages each node published, per topic (this rover's names)."""
        out: dict[str, int] = {}
        for node in self.graph_nodes.values():
            for name, n in node.stats().get('published', {}).items():
                topic = resolve_topic(self.namespace, name.lstrip('/'))
                out[topic] = out.get(topic, 0) + int(n)
        return out

    # -- run ----------------------------------------------------------------------------
    def spin(self) -> str:
        """Spin until the run ends (goal, duration, death, stall, timeout, signal); why."""
        t0 = time.monotonic()
        deadline = t0 + self.cfg.wall_timeout_s
        # step 0 may wait for discovery and the start barrier (the simulator's start-up timeout)
        sim = self.values['simulator']
        startup_s = float(self.overrides['simulator'].get('startup_timeout_s',
                                                          sim['startup_timeout_s']))
        first_step_s = startup_s + self.cfg.stall_timeout_s
        m = self.monitor
        m.last_progress = t0
        try:
            while m.done_reason is None:
                now = time.monotonic()
                if self.stop_signal:
                    self.interrupted = True
                    sigint = self.stop_signal[0] == signal.SIGINT
                    self.end_kind = 'interrupted_sigint' if sigint else 'interrupted_sigterm'
                    m.done_reason = 'interrupted (Ctrl-C)' if sigint else 'interrupted (SIGTERM)'
                    break
                if now > deadline:
                    self.end_kind, m.done_reason = 'wall_timeout', 'wall timeout'
                    break
                dead = [(n, c) for n, c in zip(self.child_names, self.children)
                        if c.poll() is not None]
                if dead:
                    name, child = dead[0]
                    how = describe_exit(child.returncode)
                    self.failure = {'node': name, 'returncode': child.returncode,
                                    'signal': signal.Signals(-child.returncode).name
                                    if -child.returncode in {int(x) for x in signal.Signals}
                                    else None,
                                    'sim_time_s': m.next_ns * 1e-9}
                    self.end_kind = 'node_died'
                    m.done_reason = f'node {name} died ({how}) at sim t={m.next_ns * 1e-9:.2f} s'
                    break
                limit = first_step_s if m.next_ns == 0 else self.cfg.stall_timeout_s
                if now - m.last_progress > limit:
                    missing = m.missing_topics()
                    self.failure = {'stalled_step_s': m.next_ns * 1e-9, 'missing_topics': missing,
                                    'waited_s': now - m.last_progress}
                    self.end_kind = 'stalled'
                    m.done_reason = (f'stalled: step t={m.next_ns * 1e-9:.2f} s incomplete after '
                                     f'{now - m.last_progress:.1f} s '
                                     f'(missing {", ".join(missing)})')
                    break
                # spin_until_future_complete runs the executor's loop natively (faster than
                # spin_once per event); the timeout lets us check children and the deadline.
                self.executor.spin_until_future_complete(m.done_future, timeout_sec=0.25)
        except KeyboardInterrupt:
            self.interrupted = True
            self.end_kind = 'interrupted_sigint'
            m.done_reason = 'interrupted (Ctrl-C)'
        except Exception as exc:  # noqa: BLE001 - one process: a node's callback crashed
            error = f'{type(exc).__name__}: {exc}'
            self.failure = {'node': None, 'error': error, 'sim_time_s': m.next_ns * 1e-9}
            self.end_kind = 'node_died'
            m.done_reason = f'a node crashed ({error}) at sim t={m.next_ns * 1e-9:.2f} s'
        if self.end_kind is None:
            self.end_kind = m.done_reason if m.done_reason in ('goal', 'duration') else 'stalled'
        if m.done_reason and not self.cfg.quiet and self.end_kind not in ('goal', 'duration'):
            print(f'[launch] {m.done_reason}', file=sys.stderr, flush=True)
        return m.done_reason or 'unknown'

    # -- stop ---------------------------------------------------------------------------
    def stop(self) -> None:
        """Stop the graph: the simulator first, drain, the others, the bag; reap children."""
        # Stop the source first, then let the recorder and monitor drain what is in flight.
        t_stop = time.monotonic()
        if self.sim_node is not None:
            self.sim_node.stop()
        if self.children and self.children[0].poll() is None:
            # the simulator (first child) first: a node stopping before it would make its
            # last step count as a late command in real-time mode. It stops stepping within
            # one loop of run_node (0.1 s).
            self.children[0].send_signal(signal.SIGINT)
        # The other nodes finish the step in flight while the monitor and recorder drain it;
        # then they are signalled and the bag is finalised before their exits are awaited.
        self._drain()
        for c in self.children[1:]:
            if c.poll() is None:
                try:
                    c.send_signal(signal.SIGINT)
                except ProcessLookupError:
                    pass
        if self.live_view is not None:
            self.live_view.close()
        if self.recorder is not None:
            try:
                self.recorder.close()
            except Exception as exc:  # noqa: BLE001 - report, keep stopping
                print(f'[launch] recorder close failed: {exc}', file=sys.stderr)
        self.stop_s = time.monotonic() - t_stop  # graph stopped, bag finalised
        stop_children(self.children)  # escalate (SIGTERM, SIGKILL) and reap every child
        self.published_steps = self._published_steps()  # the simulator's stats file (exited)
        self.final_sim_stats = self.sim_stats()
        for n in self.nodes:  # before the tmpdir goes: a simulator writes its stats file there
            try:
                n.destroy_node()
            except Exception:  # noqa: BLE001
                pass
        if self.tmpdir is not None:
            shutil.rmtree(self.tmpdir, ignore_errors=True)
        try:
            self.executor.shutdown(timeout_sec=1.0)
        except Exception:  # noqa: BLE001
            pass
        rclpy.try_shutdown(context=self.context)

    def _drain(self, quiet_s: float = 0.3, limit_s: float = 5.0, sim_wait_s: float = 1.5) -> None:
        """Spin until the graph is quiet and the recorder holds all that is known to be sent.

        Quiet: the simulator has exited and nothing new arrived for ``quiet_s``; known to be
        sent: :meth:`recorder_behind`. The simulator process (it publishes nothing more) is
        waited for at most ``sim_wait_s``; at most ``limit_s`` in all (a message a reliable
        writer has to resend can take a heartbeat period to arrive).
        """
        if not hasattr(self, 'executor'):
            return
        sim = self.children[0] if self.children else None
        def seen() -> int:
            n = sum(self.monitor.counts.values())
            return n + (sum(self.recorder.counts().values()) if self.recorder is not None else 0)
        def sim_running() -> bool:
            return sim is not None and sim.poll() is None
        exited_steps: list[int | None] = []  # its published steps, read once it has exited
        def behind() -> bool:
            if not exited_steps:
                exited_steps.append(self._published_steps())
            return bool(self.recorder_behind(exited_steps[0]))
        end = time.monotonic() + limit_s
        last, last_change = seen(), time.monotonic()
        try:
            sim_end = time.monotonic() + sim_wait_s
            while time.monotonic() < end and (
                    time.monotonic() - last_change < quiet_s
                    or (sim_running() and time.monotonic() < sim_end)
                    or (not sim_running() and behind())):
                self.executor.spin_once(timeout_sec=0.05)
                now = seen()
                if now != last:
                    last, last_change = now, time.monotonic()
        except KeyboardInterrupt:
            pass
        except Exception as exc:  # noqa: BLE001 - a crashing callback must not stop the stop
            print(f'[launch] while draining: {type(exc).__name__}: {exc}', file=sys.stderr)

    def failed_topics(self) -> set[str]:
        """Topics (this rover's names) whose publisher is the node that died, if one did."""
        node = (self.failure or {}).get('node')
        if node not in graph.NODES:
            return set()
        return {resolve_topic(self.namespace, graph.default_name(k)[1:])
                for k in graph.NODES[node].outputs}

    def recorder_behind(self, steps: int | None) -> list[str]:
        """Return the recorded topics of which the bag has fewer messages than are known sent.

        Known to be sent: what the monitor (an independent subscriber) saw, and for the
        simulator's topics its ``steps`` published steps (None: not known). The failed
        node's topics are left out: what a killed writer had in flight may never come.
        """
        if self.recorder is None:
            return []
        rec, failed = self.recorder.counts(), self.failed_topics()
        sim_topics = {resolve_topic(self.namespace, t[1:]) for t in SIM_TOPICS}
        out = []
        for t in self.recorder.topics:
            want = self.monitor.counts.get(t, 0)
            if steps is not None and t in sim_topics:
                want = max(want, steps)
            if t not in failed and rec.get(t, 0) < want:
                out.append(t)
        return out

    def sim_stats(self) -> dict[str, Any] | None:
        """Return the simulator's step/latency statistics (in-process object or its stats file)."""
        if self.final_sim_stats is not None:
            return self.final_sim_stats
        if self.sim_node is not None:
            return dict(self.sim_node.stats())
        try:
            with open(self.stats_file) as fh:
                return dict(json.load(fh))
        except (OSError, ValueError):
            return None

    def _published_steps(self) -> int | None:
        st = self.sim_stats()
        return None if st is None else int(st.get('published_steps', 0))

    def _final_landmarks(self) -> list[tuple[float, float]]:
        """Return the map of the last assembled step (the run's final map)."""
        steps = self.monitor.steps
        return list(steps[-1][1]['slam_landmarks']) if steps else []

    def summary(self, wall_s: float) -> dict[str, Any]:
        """Return the headless runner's summary of the monitored rows, plus graph and recording."""
        s = summarize(self.monitor.rows, **scoring_context(self.values), wall_s=wall_s,
                      final_landmarks=self._final_landmarks())
        s['graph'] = {'processes': self.cfg.processes, 'clock': self.cfg.clock,
                      'namespace': self.namespace,
                      'end_reason': self.monitor.done_reason, 'end_kind': self.end_kind,
                      'exit_code': EXIT_CODES.get(self.end_kind or '', 1),
                      'failure': self.failure, 'stop_s': self.stop_s,
                      'steps_lost_by_monitor': self.monitor.lost_steps,
                      'refused_by_monitor': self.monitor.refused,
                      'topic_counts_seen_by_monitor': self.monitor.counts}
        st = self.sim_stats()
        if st is not None:
            lat = sorted(st.get('latencies_s', []))
            def pct(q: float) -> float | None:
                return lat[min(len(lat) - 1, int(q * len(lat)))] if lat else None
            s['graph']['simulator'] = {
                'clock_mode': st.get('clock_mode'), 'published_steps': st.get('published_steps'),
                'late_commands': st.get('late_commands'),
                'command_timeouts': st.get('timeouts'), 'latency_p50_s': pct(0.50),
                'latency_p99_s': pct(0.99), 'latency_max_s': lat[-1] if lat else None,
                'period_s': self.sim_core.dt_s, 'barrier_wait_s': st.get('barrier_wait_s'),
                'barrier_missing': st.get('barrier_missing')}
        if self.recorder is not None:
            counted = self.published_counts()
            published = counted or None
            if published is None:
                # many processes: a topic was published at least as often as any of our two
                # independent subscribers saw it; the simulator's topics once per step
                rec = self.recorder.counts()
                published = {t: max(rec.get(t, 0), self.monitor.counts.get(t, 0))
                             for t in self.recorder.topics}
                if self.published_steps is not None:
                    for t in SIM_TOPICS:
                        t = resolve_topic(self.namespace, t[1:])
                        published[t] = max(published[t], self.published_steps)
            s['recording'] = self.recorder.report(self.published_steps, published,
                                                  failed=self.failed_topics())
            s['recording']['published_counted'] = bool(counted)
        return s


def stop_children(children: Sequence[subprocess.Popen[bytes]], grace_s: float = 3.0) -> None:
    """SIGINT, then SIGTERM, then SIGKILL, ``grace_s`` apart; reap every child."""
    for c in children:  # a stopped (SIGSTOP) child could not act on SIGINT
        if c.poll() is None:
            try:
                c.send_signal(signal.SIGCONT)
            except ProcessLookupError:
                pass
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        alive = [c for c in children if c.poll() is None]
        if not alive:
            return
        for c in alive:
            try:
                c.send_signal(sig)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + grace_s
        for c in alive:
            try:
                c.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass


def launch(cfg: LaunchConfig) -> tuple[dict[str, Any], list[dict[str, float]]]:
    """Run the graph to its end; SIGINT/SIGTERM end it cleanly (children stopped, bag closed)."""
    run = GraphRun(cfg)
    wall0 = time.monotonic()
    old = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}

    def on_signal(signum: int, _frame: Any) -> None:
        run.stop_signal.append(signum)
        fut = getattr(getattr(run, 'monitor', None), 'done_future', None)
        if fut is not None and not fut.done():
            fut.set_result('interrupted')

    for sig in old:
        signal.signal(sig, on_signal)
    try:
        run.start()
        run.spin()
    finally:
        run.stop()
        for sig, handler in old.items():
            signal.signal(sig, handler)
    wall = time.monotonic() - wall0
    return run.summary(wall), run.monitor.rows


def launch_rovers(cfgs: Sequence[LaunchConfig]
                  ) -> list[tuple[dict[str, Any], list[dict[str, float]]]]:
    """Several rovers at once on one domain, one namespace each, in this process.

    Each is a GraphRun of its own (context, monitor, recorder, summary), spun in its own thread.
    SIGINT/SIGTERM end every run. Returns (summary, rows) per rover, in ``cfgs`` order.
    """
    import threading
    spaces = [normalize_namespace(c.namespace) for c in cfgs]
    if len(set(spaces)) != len(spaces):
        raise RunError(f'two rovers in one namespace: {spaces} (give each its own)')
    runs = [GraphRun(c) for c in cfgs]
    wall0 = time.monotonic()
    old = {sig: signal.getsignal(sig) for sig in (signal.SIGINT, signal.SIGTERM)}

    def on_signal(signum: int, _frame: Any) -> None:
        for run in runs:
            run.stop_signal.append(signum)

    for sig in old:
        signal.signal(sig, on_signal)
    walls: dict[int, float] = {}
    try:
        for run in runs:
            run.start()

        def spin(i: int, run: GraphRun) -> None:
            run.spin()
            walls[i] = time.monotonic() - wall0
        threads = [threading.Thread(target=spin, args=(i, r), name=f'rover{i}', daemon=True)
                   for i, r in enumerate(runs)]
        for t in threads:
            t.start()
        for t in threads:
            while t.is_alive():  # join in slices: the main thread keeps handling signals
                t.join(timeout=0.2)
    finally:
        for run in runs:
            run.stop()
        for sig, handler in old.items():
            signal.signal(sig, handler)
    wall = time.monotonic() - wall0
    return [(run.summary(walls.get(i, wall)), run.monitor.rows) for i, run in enumerate(runs)]


def per_rover_path(path: str | None, namespace: str) -> str | None:
    """Return an output path with the rover's namespace in it.

    'bags/run.mcap' -> 'bags/run_rover1.mcap', 'bags/run' -> 'bags/run_rover1' (a bag
    directory), 'out.json' -> 'out_rover1.json' for the rover in '/rover1'.
    """
    if not path:
        return path
    tag = normalize_namespace(namespace).strip('/').replace('/', '_') or 'root'
    p = Path(path)
    return str(p.with_name(f'{p.stem}_{tag}{p.suffix}')) if p.suffix else f'{path}_{tag}'


def parse_rover(text: str) -> tuple[str, str]:
    """'/rover1=scenario.yaml' -> ('/rover1', 'scenario.yaml')."""
    ns, sep, scenario = text.partition('=')
    if not sep or not ns.strip() or not scenario.strip():
        raise RunError(f'--rover wants NAMESPACE=SCENARIO, got {text!r}')
    return normalize_namespace(ns), scenario.strip()


def main(argv: Sequence[str] | None = None) -> int:
    """Launch the graph (command line); the exit code of EXIT_CODES."""
    use_fast_discovery()  # before this process's first DDS participant (rover_bringup.dds)
    ap = argparse.ArgumentParser(prog='launch_graph', description=__doc__.split('\n\n')[0])
    ap.add_argument('--params', default=str(default_config_path('params.yaml')))
    ap.add_argument('--scenario', default=str(default_config_path('scenario_paper.yaml')))
    ap.add_argument('--processes', choices=('one', 'many'), default='one')
    ap.add_argument('--clock', choices=('lockstep', 'realtime'), default='lockstep')
    ap.add_argument('--profile', action='append', default=[],
                    help='named parameter profile from config/profiles.yaml (e.g. paper_guidance)')
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE')
    ap.add_argument('--record', help='record every topic: x.mcap (one file) or DIR (a rosbag2 '
                    'bag directory)')
    ap.add_argument('--foxglove', nargs='?', const=8765, type=int, metavar='PORT',
                    help='serve every topic over the Foxglove WebSocket protocol (default port '
                         '8765)')
    ap.add_argument('--json', help='write the summary as JSON here')
    ap.add_argument('--trajectory', help='write the per-step trajectory as CSV here')
    ap.add_argument('--wall-timeout', type=float, default=900.0,
                    help='wall-clock limit of the run [s]')
    ap.add_argument('--stall-timeout', type=float, default=STALL_TIMEOUT_S,
                    help='wall time a step may take before the run ends as stalled [s] '
                         '(default %(default)s)')
    ap.add_argument('--wait-for', action='append', default=[], metavar='NODE',
                    help='step 0 also waits until this node announces that its subscriptions are '
                         'matched (rover_common.ros.ReadyAnnouncer; e.g. a recorder_node)')
    ap.add_argument('--namespace', default='/', metavar='NS',
                    help="the rover's ROS namespace (default '/'): nodes, topics and its clock "
                         "move to NS (e.g. /rover1/slam/pose, /rover1/clock)")
    ap.add_argument('--rover', action='append', default=[], metavar='NS=SCENARIO',
                    help='run one rover per --rover at once on this domain, in namespace NS on '
                         'SCENARIO; --record/--json/--trajectory get a _NS suffix per rover')
    ap.add_argument('--executor', choices=('events', 'single'), default='events')
    ap.add_argument('--quiet', action='store_true')
    args = ap.parse_args(argv)
    for opt, val in (('--wall-timeout', args.wall_timeout),
                     ('--stall-timeout', args.stall_timeout)):
        if not (math.isfinite(val) and val > 0):
            print(f'launch_graph: error: {opt} must be a finite number > 0, got {val}',
                  file=sys.stderr)
            return 2
    try:
        cfg = LaunchConfig(params=args.params, scenario=args.scenario or None,
                           processes=args.processes, clock=args.clock,
                           overrides=overrides_from_args(args.profile, args.set),
                           record=args.record,
                           wall_timeout_s=args.wall_timeout, quiet=args.quiet,
                           executor=args.executor, stall_timeout_s=args.stall_timeout,
                           foxglove_port=args.foxglove, wait_for=tuple(args.wait_for),
                           namespace=normalize_namespace(args.namespace))
        if not args.rover:
            summary, rows = launch(cfg)
            return _report(summary, rows, args.json, args.trajectory)
        if args.namespace != '/':
            raise RunError('give --namespace or --rover NS=SCENARIO, not both')
        import dataclasses
        cfgs = []
        for i, text in enumerate(args.rover):
            ns, scenario = parse_rover(text)
            cfgs.append(dataclasses.replace(
                cfg, namespace=ns, scenario=scenario, record=per_rover_path(args.record, ns),
                foxglove_port=args.foxglove if i == 0 else None))  # one bridge sees all rovers
        results = launch_rovers(cfgs)
    except (ParamError, ScenarioError, RunError, ValueError) as exc:
        print(f'launch_graph: error: {exc}', file=sys.stderr)
        return 2
    codes = []
    for c, (summary, rows) in zip(cfgs, results):
        print(f'== rover {c.namespace} ({c.scenario})')
        codes.append(_report(summary, rows, per_rover_path(args.json, c.namespace),
                             per_rover_path(args.trajectory, c.namespace)))
    code = max(codes)  # 0 only when every rover reached its goal
    print(f'exit code {code} (the largest of the rovers\' {codes})')
    return code


def _report(summary: dict[str, Any], rows: list[dict[str, float]], json_path: str | None,
            trajectory_path: str | None) -> int:
    """Print one rover's summary, write its JSON/CSV; its exit code."""
    print(format_summary(summary))
    print(f"  ended by: {summary['graph']['end_reason']}")
    if 'recording' in summary:
        rec = summary['recording']
        print(f"  recorded to {rec.get('path')}: {rec.get('total_recorded')} messages"
              + (f", {rec['lost']} lost" if rec.get('lost') is not None else '')
              + (f", {rec['lost_from_failed_node']} of the failed node's last messages not"
                 f" recorded" if rec.get('lost_from_failed_node') else ''))
        for topic, c in rec['topics'].items():
            print(f"    {topic:28s} recorded {c['recorded']:6d}"
                  + (f" / published {c['published']:6d}" if 'published' in c else '')
                  + (f"  ({c['published'] - c['recorded']} lost)"
                     if c.get('published', 0) > c['recorded'] else ''))
        if not rec.get('published_counted'):
            print('    (many processes: published = the most any subscriber saw; simulator topics '
                  'once per step)')
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        Path(json_path).write_text(json.dumps(summary, indent=2) + '\n')
        print(f'summary written to {json_path}')
    if trajectory_path:
        write_trajectory(trajectory_path, rows)
        print(f'trajectory written to {trajectory_path}')
    code = int(summary['graph']['exit_code'])
    print(f"  exit code {code} ({summary['graph']['end_kind']})")
    return code


if __name__ == '__main__':
    sys.exit(main())
