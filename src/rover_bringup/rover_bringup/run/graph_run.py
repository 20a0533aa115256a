"""One run of the rover graph: start, spin until its :class:`Outcome`, stop, summary.

A :class:`GraphRun` starts the monitor (:mod:`.monitor`), the recorder, the six nodes (in
this process, or as children of a :class:`~.supervisor.Supervisor`) and the live view; it
spins the executor until the run has an outcome, then stops the graph in order (the
simulator first, a drain, the others, the bag, then the viewers) and summarises it as the
headless runner does.

**The stop** (:meth:`~.stop.GraphStop.stop`, :mod:`.stop`) runs in phases, the bag's close
before the viewers'; a signal during it hurries it (:class:`~.stop.StopSignals`), so SIGINT
always works.

The outcome is decided in one place, :meth:`GraphRun.end`, first come first served, by
whoever sees the end first:

* the monitor (executor thread): the goal plus the settle time, or the scenario's duration;
* the supervision thread, every ``SUPERVISE_PERIOD_S`` of steady wall time, whatever the
  executor is doing: a signal (SIGINT/SIGTERM), the wall timeout, a child that died, a step
  that did not complete within the stall timeout (a step known lost is given up first:
  :meth:`.monitor.MonitorNode.poll`);
* the spinning thread: an exception out of a node's callback (one process).

Exit codes (EXIT_CODES): 0 goal reached, 1 duration reached without the goal, 2 bad
configuration or usage, 3 a node died, 4 the graph stalled, 5 wall timeout, 6 a foreign
publisher (lockstep; real time: a step kept from completing by a refused topic), 7 the
recording failed, 8 no progress, 9 goal reached uncertain, 130 interrupted by SIGINT
(Ctrl-C), 143 interrupted by SIGTERM.
"""
from __future__ import annotations

import json
import math
import signal
import sys
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, Callable, Sequence

import rclpy
import yaml
from rclpy.context import Context
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions
from rclpy.task import Future

from rover_bringup.config import RunError
from rover_bringup.metrics import scoring_context, summarize
from rover_bringup.run.monitor import MonitorNode
from rover_bringup.run.plan import LaunchConfig, RunPlan, plan_run
from rover_bringup.run.stop import GraphStop, StopSignals, interrupted_kind
from rover_bringup.run.supervisor import ChildExit, Supervisor
from rover_common import graph
from rover_common.names import normalize_namespace, resolve_topic
from rover_common.ros import ReadyAnnouncer, make_executor
from rover_common.intruders import (FOREIGN_CHECK_PERIOD_S, Endpoint, describe,
                                    downstream_of, foreign_publishers, refusing_readers)
from rover_common.run_end import EXIT_CODES

# How a run ended -> the launcher's exit code: rover_common.run_end.EXIT_CODES (shared with
# a simulator that ends its own run).
SUPERVISE_PERIOD_S = 0.1  # ours: how often the supervision thread looks [s, steady clock]
MAX_LISTED = 100  # the summary lists at most this many stamps of given-up steps


@dataclass(frozen=True)
class Outcome:
    """How a run ended: its kind (an EXIT_CODES key), the reason in words, the failure, the code.

    Made by the constructors below, which word every end the same way everywhere.
    """

    kind: str
    reason: str
    failure: dict[str, Any] | None = None
    exit_code: int = 1

    @classmethod
    def of(cls, kind: str, reason: str, failure: dict[str, Any] | None = None) -> Outcome:
        """Return the outcome of ``kind`` with its exit code."""
        return cls(kind, reason, failure, EXIT_CODES.get(kind, 1))

    @classmethod
    def ended(cls, reason: str, kind: str | None = None) -> Outcome:
        """Return the run's own end (``RunEnd``: its reason and kind; kind None: the reason).

        'goal', 'duration', 'no progress for N s' (kind 'no_progress', exit 8), 'goal
        reached, uncertain (...)' (kind 'goal_uncertain', exit 9).
        """
        return cls.of(reason if kind is None else kind, reason)

    @classmethod
    def interrupted(cls, signum: int) -> Outcome:
        """Return the end by SIGINT (Ctrl-C) or SIGTERM."""
        kind = interrupted_kind(signum)
        return cls.of(kind, 'interrupted (Ctrl-C)' if signum == signal.SIGINT
                      else 'interrupted (SIGTERM)')

    @classmethod
    def wall_timeout(cls) -> Outcome:
        """Return the end by the wall-clock limit of the run."""
        return cls.of('wall_timeout', 'wall timeout')

    @classmethod
    def node_died(cls, child: ChildExit, sim_t_s: float) -> Outcome:
        """Return the end by a child process that exited."""
        return cls.of('node_died', f'node {child.name} died ({child.description}) at sim '
                                   f't={sim_t_s:.2f} s',
                      {'node': child.name, 'returncode': child.returncode,
                       'signal': child.signal, 'sim_time_s': sim_t_s})

    @classmethod
    def crashed(cls, exc: BaseException, sim_t_s: float) -> Outcome:
        """Return the end by a node's callback that raised (one process)."""
        error = f'{type(exc).__name__}: {exc}'
        return cls.of('node_died', f'a node crashed ({error}) at sim t={sim_t_s:.2f} s',
                      {'node': None, 'error': error, 'sim_time_s': sim_t_s})

    @classmethod
    def stalled(cls, step_s: float, missing: list[str], waited_s: float) -> Outcome:
        """Return the end by a step that did not complete within its limit."""
        return cls.of('stalled', f'stalled: step t={step_s:.2f} s incomplete after '
                                 f'{waited_s:.1f} s (missing {", ".join(missing)})',
                      {'stalled_step_s': step_s, 'missing_topics': missing,
                       'waited_s': waited_s})


    @classmethod
    def foreign(cls, topic: str, foreign: list[str], sim_t_s: float) -> Outcome:
        """Return the end by a foreign publisher on the graph's topics (lockstep)."""
        return cls.of('foreign', f'{describe(topic, foreign)} at sim t={sim_t_s:.2f} s '
                                 f'(another run or an intruder on this ROS domain)',
                      {'topic': topic, 'publishers': foreign, 'sim_time_s': sim_t_s})

    @classmethod
    def refused(cls, topic: str, foreign: list[str], readers: list[str], step_s: float,
                missing: list[str], waited_s: float) -> Outcome:
        """Return the end by a step that a refused topic kept from completing (real time)."""
        return cls.of('foreign', f'{describe(topic, foreign)}, refused by {", ".join(readers)} '
                                 f'(foreign_publishers: refuse): step t={step_s:.2f} s '
                                 f'incomplete after {waited_s:.1f} s (missing '
                                 f'{", ".join(missing)})',
                      {'topic': topic, 'publishers': foreign, 'sim_time_s': step_s,
                       'refused_by': readers, 'stalled_step_s': step_s,
                       'missing_topics': missing, 'waited_s': waited_s})

    @classmethod
    def recording_failed(cls, error: str, sim_t_s: float) -> Outcome:
        """Return the end by a recording that could not be written (full disk, I/O error)."""
        return cls.of('recording_failed', f'recording failed at sim t={sim_t_s:.2f} s: {error}',
                      {'error': error, 'sim_time_s': sim_t_s})


class GraphRun(GraphStop):
    """One rover's run: starts the graph, spins until its outcome, stops everything.

    Side outputs (the live view) attach through :meth:`attach` and use the run's public
    parts only: ``plan`` (the resolved configuration), ``context`` (the launcher's rclpy
    context), :meth:`add_node` (a node spun with the graph) and :meth:`spawn` (a supervised
    child process with the graph's environment).
    """

    def __init__(self, cfg: LaunchConfig) -> None:
        self.plan: RunPlan = plan_run(cfg)  # every configuration error is raised here
        self.cfg = cfg
        self.namespace = self.plan.namespace
        self.values = self.plan.values
        self.context = Context()
        self.outcome: Outcome | None = None
        self.stop_signal: list[int] = []  # signals received (the supervision thread acts)
        self.monitor: MonitorNode | None = None
        self.recorder: Any = None
        self.supervisor: Supervisor | None = None
        self.executor: Any = None
        self._init_stop()  # the stop's state (.stop.GraphStop)
        # foreign publishers on the topics the graph publishes (rover_common.intruders)
        self._owned = [k for k in graph.TOPICS if graph.publishers_of(k)]
        self._foreign_checked = -math.inf
        self.foreign_seen: dict[str, list[str]] = {}
        self.foreign_now: dict[str, tuple[str, list[str]]] = {}  # at the last look: topic ->
        # (its graph key, its foreign publishers)
        self.published_steps: int | None = None
        self.stats_file = ''
        self._final_sim_stats: dict[str, Any] | None = None
        self._nodes: list[Node] = []
        self._graph_nodes: dict[str, Any] = {}  # one process: graph name -> node
        self._viewers: list[Any] = []
        self._lock = threading.Lock()
        self._ended = threading.Event()
        self._done = Future()  # completed at the end: wakes the executor

    # -- what side outputs use ------------------------------------------------------------
    def add_node(self, node: Node) -> None:
        """Spin ``node`` with the graph (in this process); it is destroyed at the stop."""
        self._nodes.append(node)
        if self.executor is not None:
            self.executor.add_node(node)

    def spawn(self, name: str, module: str, values: dict[str, Any]) -> Any:
        """Start node ``name`` as a supervised child process, as the graph's nodes are."""
        assert self.supervisor is not None, 'spawn() after start()'
        return self.supervisor.spawn(name, module, values)

    def attach(self, start: Callable[[GraphRun], Any]) -> Any:
        """Start a side output ``start(run)``; its ``close()`` is called at the stop."""
        viewer = start(self)
        self._viewers.append(viewer)
        return viewer

    # -- start --------------------------------------------------------------------------
    def start(self) -> None:
        """Start the monitor, the recorder, the nodes (here or as children), the live view."""
        cfg, plan = self.cfg, self.plan
        self.supervisor = Supervisor(params=cfg.params, namespace=self.namespace)
        self.stats_file = self.supervisor.path('simulator_stats.json')
        self.overrides = {**plan.overrides,  # the simulator writes its statistics there
                          'simulator': {**plan.overrides['simulator'],
                                        'stats_file': self.stats_file}}
        # rclpy's signal handlers off: SIGINT/SIGTERM only set a flag (launch_rovers); a
        # KeyboardInterrupt raised inside a native executor callback would not unwind cleanly.
        rclpy.init(context=self.context, args=self.supervisor.context_args(),
                   signal_handler_options=SignalHandlerOptions.NO)
        self.monitor = MonitorNode(context=self.context, duration_s=plan.duration_s,
                                   dt_s=plan.dt_s, goal=plan.goal,
                                   no_progress_s=float(plan.values['simulator']['no_progress_s']),
                                   limits=plan.limits,
                                   quiet=cfg.quiet, on_end=self._on_monitor_end)
        self.add_node(self.monitor)
        if cfg.record:
            self.recorder = self._start_recorder(cfg.record)
        for name, entry in graph.NODES.items():
            if cfg.processes == 'one':
                params = [Parameter(k, value=v) for k, v in self.overrides[name].items()]
                node = entry.node_class()(context=self.context, parameter_overrides=params)
                self._graph_nodes[name] = node
                self.add_node(node)
            else:
                self.supervisor.spawn(name, entry.module, self.overrides[name])
        if plan.live_view:  # markers (+ bridge): side outputs
            from rover_bringup.live_view import attach_live_view
            self.attach(attach_live_view)
        if cfg.executor == 'events':
            self.executor = make_executor(self.context)
        else:
            from rclpy.executors import SingleThreadedExecutor
            self.executor = SingleThreadedExecutor(context=self.context)
        for n in self._nodes:
            self.executor.add_node(n)

    def _start_recorder(self, path: str) -> Any:
        from rover_bringup.recording import start_recorder
        cfg = self.cfg
        recorder = start_recorder(context=self.context, path=path, namespace=self.namespace)
        recorder.add_run_context(
            params_yaml=Path(cfg.params).read_text(),
            scenario_yaml=Path(cfg.scenario).read_text() if cfg.scenario else '',
            overrides_yaml=yaml.safe_dump({n: dict(v) for n, v in cfg.overrides.items()}))
        # joins the start barrier once every graph topic is matched to its publisher
        self.recorder_ready = ReadyAnnouncer(recorder.node, recorder.node.get_name(),
                                             lambda: not recorder.recorder.unmatched())
        # Own thread and SingleThreadedExecutor: the recorder's callbacks take the message
        # info (receive time), which this rclpy's EventsExecutor cannot deliver.
        recorder.recorder.spin_in_background()
        return recorder

    @property
    def sim_node(self) -> Any:
        """The simulator node when it runs in this process, else None."""
        return self._graph_nodes.get('simulator')

    # -- the end --------------------------------------------------------------------------
    def end(self, outcome: Outcome) -> bool:
        """End the run with ``outcome`` unless it has one already; whether it was taken.

        Any thread may call it. The monitor takes no more steps, and the executor is woken.
        """
        with self._lock:
            if self.outcome is not None:
                return False
            self.outcome = outcome
        self._ended.set()
        if self.monitor is not None:
            self.monitor.finish()
        self._done.set_result(outcome.kind)
        return True

    def _on_monitor_end(self, reason: str) -> None:
        kind = None if self.monitor is None else self.monitor.log.end.kind
        self.end(Outcome.ended(reason, kind))

    # -- run ----------------------------------------------------------------------------
    def spin(self) -> Outcome:
        """Spin until the run has its outcome (goal, duration, death, stall, timeout, signal)."""
        assert self.monitor is not None and self.executor is not None, 'spin() before start()'
        t0 = time.monotonic()
        self.monitor.restart_wait(t0)
        watch = threading.Thread(target=self._supervise, args=(t0 + self.cfg.wall_timeout_s,),
                                 name=f'supervise{self.namespace}', daemon=True)
        watch.start()
        try:
            while self.outcome is None:
                # the native loop of the executor; end() completes the future from any thread
                self.executor.spin_until_future_complete(self._done, timeout_sec=0.25)
        except Exception as exc:  # noqa: BLE001 - one process: a node's callback crashed
            self.end(Outcome.crashed(exc, self.monitor.next_ns * 1e-9))
        watch.join()
        outcome = self.outcome
        assert outcome is not None
        if not self.cfg.quiet and outcome.kind not in ('goal', 'duration'):
            print(f'[launch] {outcome.reason}', file=sys.stderr, flush=True)
        return outcome

    def _supervise(self, deadline: float) -> None:
        """Check the run every SUPERVISE_PERIOD_S until it has an outcome (own thread)."""
        while not self._ended.wait(SUPERVISE_PERIOD_S):
            outcome = self._check(time.monotonic(), deadline)
            if outcome is not None:
                self.end(outcome)

    def _check(self, now: float, deadline: float) -> Outcome | None:
        """Return the outcome the run has at ``now``, if any (signal, timeout, death, stall)."""
        m, sup = self.monitor, self.supervisor
        assert m is not None and sup is not None
        if self.stop_signal:
            return Outcome.interrupted(self.stop_signal[0])
        if now > deadline:
            return Outcome.wall_timeout()
        dead = sup.first_exit()
        if dead is not None:
            return Outcome.node_died(dead, m.next_ns * 1e-9)
        if self.recorder is not None and self.recorder.write_error:
            return Outcome.recording_failed(self.recorder.write_error, m.next_ns * 1e-9)
        intruder = self._foreign(now)
        if intruder is not None and self.cfg.clock == 'lockstep':
            return Outcome.foreign(*intruder, m.next_ns * 1e-9)
        m.poll(now)  # a step known lost is given up (counted, reported)
        limit = self.plan.first_step_limit_s if m.next_ns == 0 else self.cfg.stall_timeout_s
        waited = m.waited_s(now)
        if waited > limit:
            missing = set(m.missing_keys())
            for topic, (key, found) in self.foreign_now.items():
                readers = refusing_readers(key, self.plan.foreign_modes)
                # the step waits for what a refusing node (or one it feeds) publishes: the
                # intruder's doing; a refusing viewer feeds no step topic
                if readers and missing & downstream_of(readers):
                    return Outcome.refused(topic, found, readers, m.next_ns * 1e-9,
                                           m.missing_topics(), waited)
            o = Outcome.stalled(m.next_ns * 1e-9, m.missing_topics(), waited)
            if self.foreign_seen:  # real time: an intruder was there, say so
                o = replace(o, reason=o.reason + '; ' + '; '.join(
                    describe(t, v) for t, v in self.foreign_seen.items()))
            return o
        return None

    def _foreign(self, now: float) -> tuple[str, list[str]] | None:
        """Look for foreign publishers on the graph's topics (every FOREIGN_CHECK_PERIOD_S).

        Return the first topic with one and its publishers; every one seen is kept for the
        summary (``graph.foreign_publishers``), and what is there now in ``foreign_now``.
        Lockstep ends at once. Real time goes on (the nodes count and, with
        ``foreign_publishers: refuse``, drop); a step that then waits the stall timeout while
        a node refuses a topic with a foreign publisher ends the run as ``foreign``
        (:meth:`Outcome.refused`), not as stalled.
        """
        if now - self._foreign_checked < FOREIGN_CHECK_PERIOD_S or self.monitor is None:
            return None
        self._foreign_checked = now
        first = None
        now_seen: dict[str, tuple[str, list[str]]] = {}
        for key in self._owned:
            topic = resolve_topic(self.namespace, graph.topic(key).name)
            try:
                infos = self.monitor.get_publishers_info_by_topic(topic)
            except Exception:  # noqa: BLE001 - the context is going down
                return None
            found = foreign_publishers(
                key, [Endpoint(i.node_name, i.node_namespace) for i in infos], self.namespace)
            if found:
                seen = self.foreign_seen.setdefault(topic, [])
                seen += [f for f in found if f not in seen]
                first = first or (topic, found)
                now_seen[topic] = (key, found)
        self.foreign_now = now_seen
        return first

    # -- stop ---------------------------------------------------------------------------
    # -- accounting -----------------------------------------------------------------------
    def published_counts(self) -> dict[str, int]:
        """One process: the messages each node published, per topic (this rover's names)."""
        out: dict[str, int] = {}
        for node in self._graph_nodes.values():
            for name, n in node.stats().get('published', {}).items():
                topic = resolve_topic(self.namespace, name.lstrip('/'))
                out[topic] = out.get(topic, 0) + int(n)
        return out

    def failed_topics(self) -> set[str]:
        """Topics (this rover's names) whose publisher is the node that died, if one did."""
        from rover_bringup.recording import node_topics
        failure = self.outcome.failure if self.outcome is not None else None
        return node_topics((failure or {}).get('node'), self.namespace)

    def sim_stats(self) -> dict[str, Any] | None:
        """Return the simulator's step/latency statistics (in-process object or its stats file)."""
        if self._final_sim_stats is not None:
            return self._final_sim_stats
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

    @property
    def rows(self) -> list[dict[str, float]]:
        """The trajectory rows the monitor assembled (the headless runner's)."""
        return self.monitor.rows if self.monitor is not None else []

    def summary(self, wall_s: float) -> dict[str, Any]:
        """Return the headless runner's summary of the monitored rows, plus graph and recording."""
        m = self.monitor
        assert m is not None, 'summary() before start()'
        o = self.outcome or Outcome.of('unknown', 'not ended')
        s = summarize(m.rows, **scoring_context(self.values), wall_s=wall_s,
                      final_landmarks=m.final_landmarks, end_reason=m.log.reason)
        s['graph'] = {'processes': self.cfg.processes, 'clock': self.cfg.clock,
                      'namespace': self.namespace,
                      'end_reason': o.reason, 'end_kind': o.kind, 'exit_code': o.exit_code,
                      'failure': o.failure, 'stop_s': self.stop_s,
                      'stop_phases': list(self.stop_log),
                      'stop_phase_s': dict(self.stop_phase_s),
                      'stop_hurried_by': (None if self.hurried is None
                                          else signal.Signals(self.hurried).name),
                      'steps_lost_by_monitor': m.lost_steps,
                      'lost_step_times_s': m.lost_step_times_s[:MAX_LISTED],
                      'longest_step_wait_s': m.longest_wait_s,
                      'refused_by_monitor': m.refused,
                      'foreign_publishers': dict(self.foreign_seen),
                      'topic_counts_seen_by_monitor': m.counts}
        st = self.sim_stats()
        if st is not None:
            lat = sorted(st.get('latencies_s', []))

            def pct(q: float) -> float | None:
                return lat[min(len(lat) - 1, int(q * len(lat)))] if lat else None
            s['graph']['simulator'] = {
                'clock_mode': st.get('clock_mode'), 'published_steps': st.get('published_steps'),
                'late_commands': st.get('late_commands'),
                'overruns': st.get('overruns'), 'longest_gap_s': st.get('longest_gap_s'),
                'command_timeouts': st.get('timeouts'), 'latency_p50_s': pct(0.50),
                'latency_p99_s': pct(0.99), 'latency_max_s': lat[-1] if lat else None,
                'period_s': self.plan.dt_s, 'barrier_wait_s': st.get('barrier_wait_s'),
                'barrier_missing': st.get('barrier_missing'),
                'foreign_publishers': st.get('foreign_publishers') or {},
                'foreign_messages': st.get('foreign_messages') or {}}
        if self.recorder is not None:
            s['recording'] = self.recorder.run_report(
                counted=self.published_counts(), seen=m.counts, sim_steps=self.published_steps,
                failed=self.failed_topics())
        return s


def launch_rovers(cfgs: Sequence[LaunchConfig]
                  ) -> list[tuple[dict[str, Any], list[dict[str, float]]]]:
    """Run rovers at once on one domain, one namespace each, in this process.

    One rover is ``launch_rovers([cfg])``. Each is a GraphRun of its own (context, monitor,
    recorder, summary), spun in its own thread. SIGINT/SIGTERM end every run cleanly
    (children stopped, bag closed). Returns (summary, rows) per rover, in ``cfgs`` order.
    """
    spaces = [normalize_namespace(c.namespace) for c in cfgs]
    if len(set(spaces)) != len(spaces):
        raise RunError(f'two rovers in one namespace: {spaces} (give each its own)')
    runs = [GraphRun(c) for c in cfgs]
    wall0 = time.monotonic()
    signals = StopSignals(runs)
    signals.install()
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
        signals.restore()
    wall = time.monotonic() - wall0
    return [(run.summary(walls.get(i, wall)), run.rows) for i, run in enumerate(runs)]


def launch(cfg: LaunchConfig) -> tuple[dict[str, Any], list[dict[str, float]]]:
    """Run one rover to its end: ``launch_rovers([cfg])``; its (summary, rows)."""
    return launch_rovers([cfg])[0]
