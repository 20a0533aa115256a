"""The monitor node: the graph's step topics in, trajectory rows and the end of the run out.

A node shell around :mod:`rover_bringup.run.assembler`: it subscribes to every topic of
``rover_common.graph.MONITOR_INPUTS`` and to the rover's clock, decodes each message with
its topic's codec (``rover_common.messages``) as the nodes do (what a node would drop as
bad input is dropped here too and counted in ``refused``), and hands the values to a
:class:`~rover_bringup.run.assembler.StepAssembler`; every complete step goes into a
:class:`~rover_bringup.run.assembler.StepLog` (the headless runner's rows and end rule).

Thread-safe: the executor's thread delivers messages while the run's supervision thread
calls :meth:`MonitorNode.poll` (a step known lost is given up there), :meth:`~MonitorNode.
waited_s` and :meth:`~MonitorNode.finish`; every entry point holds the node's lock.
"""
from __future__ import annotations

import math
import sys
import threading
import time
from typing import Any, Callable, Mapping

from rclpy.context import Context
from rclpy.node import Node
from rosgraph_msgs.msg import Clock

from rover_bringup.run.assembler import LOST_STEP_GRACE_S, Step, StepAssembler, StepLog
from rover_bringup.run.plan import MONITOR_NODE, array_limits
from rover_common import codec, graph, messages
from rover_common.names import resolve_topic
from rover_common.ros import (CLOCK_SUB_QOS, CLOCK_TOPIC, MAX_CLOCK_JUMP_NS, STEP_SUB_QOS,
                              ReadyAnnouncer, all_matched, message_class)

# What the monitor assembles per step: graph key -> its ROS message class.
MONITOR_TOPICS = {k: message_class(graph.topic(k).type) for k in graph.MONITOR_INPUTS}
REPORTED_LOST = 5  # the first given-up steps are reported one by one, then every 100th


class MonitorNode(Node):
    """Assembles per-step rows from the graph's topics; decides when the run is over.

    The run ends as the headless runner ends it (``rover_common.run_end.RunEnd``): the goal
    plus the settle time, no progress for ``no_progress_s`` (the simulator's parameter; 0 =
    never), or the scenario's duration; ``on_end(reason)`` is then called once (in the thread
    that completed the step; the end's kind is ``self.log.end.kind``). ``limits`` are the
    array limits of :func:`rover_bringup.run.plan.array_limits` (an array longer than its
    readers accept is dropped here too).
    """

    def __init__(self, *, context: Context, duration_s: float, dt_s: float,
                 goal: tuple[float, float], no_progress_s: float = 0.0,
                 limits: Mapping[str, int] | None = None,
                 progress_every_s: float = 20.0, quiet: bool = False,
                 on_end: Callable[[str], None] | None = None,
                 grace_s: float = LOST_STEP_GRACE_S) -> None:
        super().__init__(MONITOR_NODE, context=context)
        self.lock = threading.RLock()
        self.assembler = StepAssembler(tuple(MONITOR_TOPICS), codec.step_time_ns(1, dt_s),
                                       grace_s)
        self.log = StepLog(duration_s, dt_s, goal=goal, no_progress_s=no_progress_s)
        self.goal = goal
        self.quiet = quiet
        self.on_end = on_end
        self.finished = False  # the run is over: no more steps are taken
        self.progress_every_s = progress_every_s
        self._next_progress = 0.0
        self.wall0 = time.monotonic()
        self.last_progress = self.wall0  # wall time of the last step taken or given up
        self.longest_wait_s = 0.0  # the longest wall time between two steps taken
        self.refused: dict[str, int] = {}  # messages the topic's codec (or limit) refused
        # the names this rover's topics have in its namespace (relative names, resolved)
        self.names = {k: resolve_topic(self.get_namespace(), graph.topic(k).name)
                      for k in MONITOR_TOPICS}
        self.counts: dict[str, int] = {self.names[k]: 0 for k in MONITOR_TOPICS}
        self.clock_name = resolve_topic(self.get_namespace(), CLOCK_TOPIC)
        limits = dict(array_limits({}) if limits is None else limits)
        for key, typ in MONITOR_TOPICS.items():
            self.create_subscription(typ, graph.topic(key).name,
                                     self._make_cb(key, limits.get(key)), STEP_SUB_QOS, raw=True)
        self.create_subscription(Clock, CLOCK_TOPIC, self._on_clock, CLOCK_SUB_QOS, raw=True)
        self.ready = ReadyAnnouncer(self, self.get_name(), lambda: all_matched(self.subscriptions))

    # -- what the run reads -------------------------------------------------------------
    @property
    def rows(self) -> list[dict[str, float]]:
        """Trajectory rows of the steps taken (the headless runner's)."""
        return self.log.rows

    @property
    def final_landmarks(self) -> list[tuple[float, float]]:
        """The map of the last step taken (the run's final map)."""
        return self.log.final_landmarks

    @property
    def goal_t(self) -> float | None:
        """When the goal was first reached [s] (None before)."""
        return self.log.goal_time_s

    @property
    def next_ns(self) -> int:
        """The stamp of the step the monitor waits for [ns]."""
        return self.assembler.next_ns

    @property
    def lost_steps(self) -> int:
        """How many steps were given up (known lost)."""
        return len(self.assembler.lost)

    @property
    def lost_step_times_s(self) -> list[float]:
        """The stamps of the steps given up [s]."""
        return [t * 1e-9 for t in self.assembler.lost]

    def missing_keys(self) -> list[str]:
        """Topic keys (rover_common.graph) the next step still waits for."""
        with self.lock:
            return list(self.assembler.missing())

    def missing_topics(self) -> list[str]:
        """Topics the next step still waits for."""
        with self.lock:
            return [self.names[k] for k in self.assembler.missing()]

    def waited_s(self, now: float) -> float:
        """Wall time since the last step was taken or given up [s]."""
        return now - self.last_progress

    def restart_wait(self, now: float) -> None:
        """Count the wait for the next step from ``now`` (the run's spin starts)."""
        with self.lock:
            self.last_progress = now

    def poll(self, now: float) -> None:
        """Give up the next step if it is known lost (then take the steps after it)."""
        with self.lock:
            missing = self.assembler.missing()
            before = self.lost_steps
            steps = self.assembler.poll(now)
            if self.lost_steps > before:
                self.last_progress = now
                n = self.lost_steps
                if not self.quiet and (n <= REPORTED_LOST or n % 100 == 0):
                    t = self.assembler.lost[-1] * 1e-9
                    print(f'[launch] gave up step t={t:.2f} s: it can no longer complete '
                          f'(missing {", ".join(self.names[k] for k in missing)}; {n} given '
                          f'up so far)', file=sys.stderr, flush=True)
            self._take(steps)

    def finish(self) -> None:
        """Take no more steps (the run is over)."""
        with self.lock:
            self.finished = True

    # -- subscriptions --------------------------------------------------------------------
    def _make_cb(self, key: str, limit: int | None) -> Any:
        # Serialized subscriptions decoded with the topic's codec (rover_common.messages), as
        # the nodes decode them: rows are built from the values the nodes used.
        name = self.names[key]
        decode = messages.CODECS[key].decode
        asm = self.assembler

        def cb(data: bytes) -> None:
            with self.lock:
                self.counts[name] += 1
                try:
                    t_ns, value = decode(data)
                except messages.BadMessage:
                    self._refuse(name)
                    return
                if t_ns < asm.next_ns:
                    return  # a step already taken (duplicate or replayed history)
                if limit is not None and len(value) > limit:
                    self._refuse(name)
                    return  # dropped by the nodes that read it too
                self._take(asm.offer(key, t_ns, value))
        return cb

    def _on_clock(self, data: bytes) -> None:
        # as the nodes take it (RoverNode._on_clock): decoded by its codec, a jump ignored
        with self.lock:
            try:
                t = messages.CODECS['clock'].decode(data)[0]
            except messages.BadMessage:
                self._refuse(self.clock_name)
                return
            last = self.assembler.clock_ns
            if last is not None and t > last + MAX_CLOCK_JUMP_NS:
                self._refuse(self.clock_name)
                return
            self._take(self.assembler.clock(t))

    def _refuse(self, name: str) -> None:
        self.refused[name] = self.refused.get(name, 0) + 1

    # -- steps ------------------------------------------------------------------------
    def _take(self, steps: list[Step]) -> None:
        """Log complete steps: rows, progress, the end rule."""
        if not steps:
            return
        now = time.monotonic()
        if self.log.steps:  # step 0 waits for the start barrier: not a pause
            self.longest_wait_s = max(self.longest_wait_s, now - self.last_progress)
        self.last_progress = now
        for t_ns, group in steps:
            if self.finished:
                return
            reason = self.log.take(t_ns, group)
            self._report_progress(t_ns, group, now)
            if reason is not None:
                self.finished = True
                if self.on_end is not None:
                    self.on_end(reason)

    def _report_progress(self, t_ns: int, group: Mapping[str, Any], now: float) -> None:
        t = t_ns * 1e-9
        if self.quiet or t < self._next_progress:
            return
        self._next_progress = t + self.progress_every_s
        truth = group['ground_truth']
        dist = math.hypot(truth.x_m - self.goal[0], truth.y_m - self.goal[1])
        wall = now - self.wall0
        print(f'[launch] sim t={t:7.2f} s  distance to goal {dist:5.2f} m  '
              f'detections {self.log.detections}'
              f'  ({t / wall if wall > 0 else 0:.0f}x real time)', flush=True)
