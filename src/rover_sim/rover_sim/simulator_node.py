"""Terrain-and-dynamics simulator node: eqs. (1)-(6), (44)-(45) behind ROS topics.

Publishes, for every control step k (stamp t_k = k dT) -- names relative to the node's
namespace, shown here in the default namespace '/':
  /clock                     rosgraph_msgs/Clock         sim time t_k
  /rover/ground_truth        geometry_msgs/PoseStamped   map        true pose
  /rover/ground_truth_twist  geometry_msgs/TwistStamped  base_link  true (v, omega)
  /rover/odometry            geometry_msgs/TwistStamped  base_link  track odometry (noisy)
Subscribes:
  /control/thrust            geometry_msgs/WrenchStamped base_link  U_c, -M_c
  /guidance/velocity         geometry_msgs/TwistStamped  map        the hold flag (``end_run``)

Clock modes (parameter ``clock_mode``):
  lockstep -- step k+1 is computed only when the command stamped t_k has arrived (or after
              ``command_timeout_s`` of wall time: the last command is held and a warning
              logged; for step 0, ``startup_timeout_s``, since discovery may take longer).
  realtime -- a wall timer steps every dT once the first command has arrived (or after
              ``startup_timeout_s``); a command that has not arrived by the next tick is
              late: the last one is held and counted. A tick that comes more than
              OVERRUN_PERIODS periods after the last one (the process was paused or starved)
              is an overrun: counted (``overruns``), with the longest gap (``longest_gap_s``).

The end of a run (parameter ``end_run``, on by default): the simulator ends the run as the
launcher's monitor and the headless runner do (``rover_common.run_end.RunEnd``, fed with the
guidance's hold flag step by step): at the goal plus the settle time, or at the duration, it
logs the reason, stops stepping and exits 0. The other nodes stay up, idle, as any driver node
does when its inputs stop; stop them with Ctrl-C. The launcher sets ``end_run`` false, since
its monitor ends the run and stops every node.

Thin node: the step is ``rover_sim.stepper.SimulatorStepper``; the values cross the wire
with ``rover_common.messages.CODECS``. This node keeps only the clock logic, the start
barrier and the step statistics (``stats()``).
"""
from __future__ import annotations

import json
import time
from typing import Any, Mapping

from rclpy.clock import Clock as RosClock, ClockType

from rover_common.messages import CODECS, BadMessage, Thrust, Velocity
from rover_common.names import parse_names
from rover_common.ros import BARRIER_SETTLE_S, RoverNode, StartBarrier, run_node, writers_matched
from rover_common.intruders import describe
from rover_common.run_end import EXIT_CODES, RunEnd
from rover_sim.stepper import build_sim_stepper

MAX_LATENCIES = 200_000  # command latencies kept for the statistics (ours)
OVERRUN_PERIODS = 1.5  # ours: real time, a tick this many periods after the last is an overrun
END_DELIVERY_S = 1.0  # ours: the end of a run waits this long at most for its last messages' acks


class SimulatorNode(RoverNode):
    """The simulated rover: clock source, lockstep/realtime stepping, start barrier."""

    NODE = 'simulator'
    LIVE = frozenset({'command_timeout_s'})
    STAMP_HORIZON = False  # on_thrust accepts only the current step's stamp
    ANNOUNCE_READY = False  # the simulator is the start barrier

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.stepper = build_sim_stepper(self.values)
        self.mode = self.values['clock_mode']
        self.command = Thrust(0.0, 0.0)
        self.waiting_since: float | None = None
        self.published_at: float | None = None
        self.received_for_k: Thrust | None = None
        self._finished = False
        self.step_stats: dict[str, Any] = {
            'clock_mode': self.mode, 'steps': 0, 'published_steps': 0, 'late_commands': 0,
            'timeouts': 0, 'overruns': 0, 'longest_gap_s': 0.0, 'latencies_s': []}
        self._last_tick: float | None = None  # real time: wall time of the last stepping tick
        self._encode = {key: CODECS[key].encode for key in self.entry.outputs}
        self.advertise_outputs()
        self.thrust_sub = self.subscribe('thrust', self.on_thrust)
        # The run's end, decided here when no launcher does (``end_run``): RunEnd on the
        # guidance's hold flag, one update per step in stamp order.
        self.run_end: RunEnd | None = None
        self.run_over = False  # run_node returns once this is set, with exit_code
        self.exit_code = 0
        self._end_stamp_ns = -1
        if self.values['end_run']:
            self.run_end = RunEnd(self.stepper.duration_s, self.stepper.dt_s)
            self.subscribe('velocity', self.on_velocity)
        # Start barrier (ours): step 0 waits until these nodes announce that all their
        # subscriptions are matched (rover_common.ros.ReadyAnnouncer), or startup_timeout_s.
        self._ready_since: float | None = None
        self.barrier = StartBarrier(self, parse_names(self.values['start_barrier_nodes']))
        self.started = False
        self.start_wall = time.monotonic()
        # Timers run on the steady wall clock: with use_sim_time the node clock would
        # wait for the very /clock this node is the source of.
        steady = RosClock(clock_type=ClockType.STEADY_TIME)
        if self.mode == 'lockstep':
            self.timer = self.create_timer(0.02, self.on_lockstep_timer, clock=steady)
        else:
            self.timer = self.create_timer(self.stepper.dt_s, self.on_realtime_tick,
                                           clock=steady)
        self.running = True
        scenario = self.values['scenario_file'] or 'params'
        self.get_logger().info(
            f'simulator: {self.mode} mode, dT={self.stepper.dt_s} s, scenario={scenario}, '
            f'seed={self.stepper.seed}')

    # -- parameters -------------------------------------------------------------------
    def validate(self, values: Mapping[str, Any]) -> None:
        """Build a candidate stepper (raises on invalid values)."""
        build_sim_stepper(values)

    # -- run state --------------------------------------------------------------------
    @property
    def k(self) -> int:
        """The current step index."""
        return self.stepper.k

    @property
    def t_ns(self) -> int:
        """The stamp of the current step [ns]."""
        return self.stepper.t_ns

    @property
    def finished(self) -> bool:
        """True once the duration is reached or the node was stopped."""
        return self._finished or self.stopped

    def stop(self) -> None:
        """Stop stepping: nothing more is integrated or published."""
        super().stop()
        self._finished = True

    def stats(self) -> dict[str, Any]:
        """Counters plus the step statistics (steps, latencies, barrier wait)."""
        return {**super().stats(), **self.step_stats}

    # -- stepping ---------------------------------------------------------------------
    def publish_step(self) -> None:
        """Publish the state of step k (clock first)."""
        o = self.stepper.outputs()
        enc = self._encode
        clock = enc['clock'](o.t_ns, None)
        truth = enc['ground_truth'](o.t_ns, o.truth)
        twist = enc['ground_truth_twist'](o.t_ns, o.truth_twist)
        odometry = enc['odometry'](o.t_ns, o.odometry)
        self.received_for_k = None
        self.publish('clock', clock)
        self.published_at = time.monotonic()
        self.publish('ground_truth', truth)
        self.publish('ground_truth_twist', twist)
        self.publish('odometry', odometry)
        self.step_stats['published_steps'] += 1
        self.waiting_since = self.published_at

    def advance(self, thrust: Thrust) -> None:
        """Integrate [t_k, t_k+1] holding ``thrust`` and publish step k+1."""
        self.command = thrust
        more = self.stepper.advance(thrust)
        self.step_stats['steps'] = self.stepper.k
        if not more:
            if self.run_end is not None:
                self.end_run('duration')
            elif not self._finished:
                self.get_logger().info(
                    f'simulator: duration {self.stepper.duration_s} s reached; stopping')
            self._finished = True
            return
        self.publish_step()

    def on_velocity(self, stamp_ns: int, velocity: Velocity) -> None:
        """Feed the run's end with step ``stamp_ns``'s hold flag (``end_run``)."""
        if self.run_end is None or stamp_ns <= self._end_stamp_ns or stamp_ns > self.t_ns:
            return  # a repeated, stale or not yet stepped stamp: RunEnd takes each step once
        self._end_stamp_ns = stamp_ns
        reason = self.run_end.update(stamp_ns, velocity.hold, goal_status=velocity.goal_status)
        if reason is not None:
            self.end_run(self.run_end.kind or reason, reason)

    def end_run(self, reason: str, detail: str = '') -> None:
        """Stop stepping, log why the run ended and let ``run_node`` return.

        The exit code is 0 at the goal or the duration (the run is over, as planned), and
        ``EXIT_CODES['foreign']`` when a foreign publisher ended a lockstep run.
        """
        if self.run_over:
            return
        self._finished = True
        self.run_over = True
        t = self.t_ns * 1e-9
        if reason == 'goal':
            what = (f'goal reached at t={self.run_end.goal_time_s:.2f} s '
                    f'(+{self.run_end.settle_s:.1f} s settle)')
        elif reason == 'duration':
            what = f'duration {self.stepper.duration_s} s reached'
        else:  # a foreign publisher, or the goal reached without certainty
            what = detail
            self.exit_code = EXIT_CODES.get(reason, 1)
        log = self.get_logger().info if self.exit_code == 0 else self.get_logger().error
        log(f'simulator: run ended at t={t:.2f} s, {reason}: {what}; exiting')
        self.wait_for_delivery(END_DELIVERY_S)  # the last step's messages reach their readers

    def on_foreign(self, topic: str, foreign: list[str]) -> None:
        """Lockstep: a foreign publisher ends the run at once (``end_run``); else counted."""
        if self.mode == 'lockstep' and self.run_end is not None:
            self.end_run('foreign', describe(topic, foreign))

    def on_thrust(self, stamp_ns: int, thrust: Thrust) -> None:
        """Take the command for the current step (any other stamp is dropped)."""
        if stamp_ns != self.t_ns:
            late = ' (stale)' if stamp_ns < self.t_ns else ' (from the future)'
            raise BadMessage(f'thrust stamped {stamp_ns * 1e-9:.3f} s, current step is '
                             f'{self.t_ns * 1e-9:.3f} s{late}')
        if self.received_for_k is not None:
            raise BadMessage('second thrust command for the same step')
        self.received_for_k = thrust
        if self.published_at is not None:
            latencies = self.step_stats['latencies_s']
            if len(latencies) < MAX_LATENCIES:
                latencies.append(time.monotonic() - self.published_at)
        if self.mode == 'lockstep' and not self.finished:
            self.advance(thrust)

    def _graph_ready(self) -> bool:
        # volatile inputs (issue 10): the command subscription itself must be matched (the
        # reader side), every barrier node ready, and each of our publishers matched to every
        # subscriber the graph knows of (the writer side) -- without a break for
        # BARRIER_SETTLE_S, so that reader endpoints discovered a little late are counted
        ok = (self.thrust_sub.get_publisher_count() > 0 and not self.barrier.missing()
              and writers_matched(self))
        now = time.monotonic()
        if not ok:
            self._ready_since = None
            return False
        if self._ready_since is None:
            self._ready_since = now
        return now - self._ready_since >= BARRIER_SETTLE_S

    def _start(self) -> None:
        """Publish step 0: the barrier is complete, or the start-up timeout has passed."""
        self.started = True
        missing = self.barrier.missing()
        wait_s = time.monotonic() - self.start_wall
        self.step_stats['barrier_wait_s'] = wait_s
        self.step_stats['barrier_missing'] = missing
        if missing or self.thrust_sub.get_publisher_count() == 0:
            self.get_logger().warning(
                f'start barrier incomplete after {wait_s:.1f} s '
                f'(not ready: {", ".join(missing) or "no command (thrust) publisher"}); '
                f'starting anyway')
        self.publish_step()

    def _startup_over(self, now: float) -> bool:
        return now - self.start_wall > self.values['startup_timeout_s']

    def on_lockstep_timer(self) -> None:
        """Lockstep: start when ready; hold the last command after a timeout."""
        if self.finished:
            return
        now = time.monotonic()
        if not self.started:
            if self._graph_ready() or self._startup_over(now):
                self._start()
            return
        # The command of step 0 may take as long as a multi-process graph's first step, so it
        # gets the start-up timeout.
        limit = self.values['command_timeout_s']
        if self.k == 0:
            limit = max(limit, self.values['startup_timeout_s'])
        if self.waiting_since is not None and now - self.waiting_since > limit:
            self.step_stats['timeouts'] += 1
            self.get_logger().warning(
                f'no command for t={self.t_ns * 1e-9:.2f} s after {limit} s; '
                f'holding the last command ({self.step_stats["timeouts"]} timeouts)')
            self.advance(self.command)

    def on_realtime_tick(self) -> None:
        """Realtime: one step per wall tick; a command not there in time is late (held)."""
        if self.finished:
            return
        now = time.monotonic()
        if not self.started:
            if self._graph_ready() or self._startup_over(now):
                self._start()
            return
        refusing = self.foreign_mode == 'refuse' and bool(self.foreign)
        if (self.k == 0 and self.received_for_k is None and not self._startup_over(now)
                and not refusing):
            # The wall clock starts with the first command: before it, the graph is still
            # discovering itself (multi-process), which is not a late command. While foreign
            # commands are refused, none may come: the clock starts, the last command is held.
            return
        self._count_overrun(now)
        if self.received_for_k is None:
            self.step_stats['late_commands'] += 1
            self.warn_limited('late', f'command for t={self.t_ns * 1e-9:.2f} s is late; '
                                      f'holding the last one '
                                      f'({self.step_stats["late_commands"]} late)')
            self.advance(self.command)
        else:
            self.advance(self.received_for_k)

    def _count_overrun(self, now: float) -> None:
        """Count a stepping tick that came more than OVERRUN_PERIODS periods after the last."""
        last, self._last_tick = self._last_tick, now
        if last is None:
            return
        gap = now - last
        st = self.step_stats
        st['longest_gap_s'] = max(st['longest_gap_s'], gap)
        if gap > OVERRUN_PERIODS * self.stepper.dt_s:
            st['overruns'] += 1
            self.warn_limited('overrun', f'real-time step t={self.t_ns * 1e-9:.2f} s came '
                                         f'{gap:.2f} s after the last one (period '
                                         f'{self.stepper.dt_s} s; {st["overruns"]} overruns)')

    def write_stats(self) -> None:
        """Write ``stats()`` to ``stats_file`` (if set), as JSON."""
        path = self.values['stats_file']
        if path:
            with open(path, 'w') as fh:
                json.dump(self.stats(), fh)

    def destroy_node(self) -> None:
        """Write the statistics, then destroy the node."""
        try:
            self.write_stats()
        finally:
            super().destroy_node()


def main(args: list[str] | None = None) -> int:
    """Run the simulator node (``ros2 run rover_sim simulator``)."""
    return run_node(SimulatorNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
