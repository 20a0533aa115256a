"""Terrain-and-dynamics simulator node: eqs. (1)-(6), (44)-(45) behind ROS topics.

Publishes, for every control step k (stamp t_k = k dT) -- names relative to the node's
namespace, shown here in the default namespace '/':
  /clock                     rosgraph_msgs/Clock         sim time t_k
  /rover/ground_truth        geometry_msgs/PoseStamped   map        true pose
  /rover/ground_truth_twist  geometry_msgs/TwistStamped  base_link  true (v, omega)
  /rover/odometry            geometry_msgs/TwistStamped  base_link  track odometry (noisy V, omega)
Subscribes:
  /control/thrust            geometry_msgs/WrenchStamped base_link  force.x = U_c, torque.z = -M_c

Clock modes (parameter ``clock_mode``):
  lockstep -- step k+1 is computed only when the command stamped t_k has arrived (or after
              ``command_timeout_s`` of wall time: the last command is held and a warning logged;
              for step 0, ``startup_timeout_s``, since discovery may take longer).
  realtime -- a wall timer steps every dT once the first command has arrived (or after
              ``startup_timeout_s``); a command that has not arrived by the next tick is
              late: the last one is held and counted.
"""
from __future__ import annotations

import json
import time
from typing import Any, Mapping

from builtin_interfaces.msg import Time
from geometry_msgs.msg import PoseStamped, TwistStamped, WrenchStamped
from rclpy.clock import Clock as RosClock, ClockType
from rosgraph_msgs.msg import Clock

from rover_common import codec
from rover_common.ros import (BARRIER_SETTLE_S, BASE_FRAME, CLOCK_QOS, CLOCK_TOPIC, MAP_FRAME, STEP_QOS,
                              STEP_SUB_QOS, BadMessage, RoverNode, StartBarrier, finite_values,
                              header_ns, parse_names, run_node, writers_matched)
from rover_sim.dynamics import RoverState, TrackInputs, measure_odometry, thrusts_from_force_moment
from rover_sim.settings import ODOMETRY_STREAM, SIM_SPECS, SimCore, apply_scenario, build_sim, rng_stream

MAX_THRUST_N = 100.0  # a command above this is absurd for a 0.48 kg rover


def to_time(t_ns: int) -> Time:
    sec, nsec = codec.ns_to_stamp(t_ns)
    return Time(sec=sec, nanosec=nsec)


class SimulatorNode(RoverNode):
    SPECS = SIM_SPECS
    LIVE = frozenset({'command_timeout_s'})
    STAMP_HORIZON = False  # on_thrust accepts only the current step's stamp
    ANNOUNCE_READY = False  # the simulator is the start barrier

    def __init__(self, **kwargs: Any) -> None:
        self.core: SimCore | None = None
        super().__init__('simulator', **kwargs)
        values, scenario = apply_scenario(self.values)
        self.core = build_sim(values)
        self.mode = values['clock_mode']
        self.duration_s = values['duration_s']
        self.state: RoverState = self.core.start
        self.rng = rng_stream(values['seed'], ODOMETRY_STREAM)
        self.step_ns = round(self.core.dt_s * 1e9)
        self.k = 0
        self.command = TrackInputs(0.0, 0.0)
        self.waiting_since: float | None = None
        self.published_at: float | None = None
        self.received_for_k: TrackInputs | None = None
        self.finished = False
        self.stats: dict[str, Any] = {'clock_mode': values['clock_mode'], 'steps': 0, 'published_steps': 0, 'late_commands': 0, 'timeouts': 0,
                                      'latencies_s': []}
        self.pub_clock = self.create_publisher(Clock, CLOCK_TOPIC, CLOCK_QOS)
        self.pub_truth = self.create_publisher(PoseStamped, 'rover/ground_truth', STEP_QOS)
        self.pub_truth_twist = self.create_publisher(TwistStamped, 'rover/ground_truth_twist',
                                                     STEP_QOS)
        self.pub_odom = self.create_publisher(TwistStamped, 'rover/odometry', STEP_QOS)
        self.thrust_sub = self.create_subscription(WrenchStamped, 'control/thrust',
                                 self.guarded('/control/thrust', self.on_thrust), STEP_SUB_QOS)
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
            self.timer = self.create_timer(self.core.dt_s, self.on_realtime_tick, clock=steady)
        self.running = True
        self.get_logger().info(
            f'simulator: {self.mode} mode, dT={self.core.dt_s} s, '
            f'scenario={scenario.name if scenario else "params"}, seed={values["seed"]}')

    # -- parameters -------------------------------------------------------------------
    def validate(self, values: Mapping[str, Any]) -> None:
        build_sim(apply_scenario(values)[0])

    # -- stepping ---------------------------------------------------------------------
    @property
    def t_ns(self) -> int:
        return self.k * self.step_ns

    def publish_step(self) -> None:
        """Publish the state of step k (clock first)."""
        stamp = to_time(self.t_ns)
        s = self.state
        self.pub_clock.publish(Clock(clock=stamp))
        pose = PoseStamped()
        pose.header.stamp, pose.header.frame_id = stamp, MAP_FRAME
        pose.pose.position.x, pose.pose.position.y = s.x_m, s.y_m
        q = codec.yaw_to_quaternion(s.psi_rad)
        o = pose.pose.orientation
        o.x, o.y, o.z, o.w = q
        truth_twist = TwistStamped()
        truth_twist.header.stamp, truth_twist.header.frame_id = stamp, BASE_FRAME
        truth_twist.twist.linear.x, truth_twist.twist.angular.z = s.v_mps, s.omega_radps
        odo = measure_odometry(s, self.core.odometry_noise, self.rng)
        odom = TwistStamped()
        odom.header.stamp, odom.header.frame_id = stamp, BASE_FRAME
        odom.twist.linear.x, odom.twist.angular.z = odo.speed_mps, odo.yaw_rate_radps
        self.received_for_k = None
        self.published_at = time.monotonic()
        self.pub_truth.publish(pose)
        self.pub_truth_twist.publish(truth_twist)
        self.pub_odom.publish(odom)
        self.stats['published_steps'] += 1
        self.waiting_since = self.published_at

    def advance(self, inputs: TrackInputs) -> None:
        """Integrate [t_k, t_k+1] holding ``inputs`` and publish step k+1."""
        self.command = inputs
        self.state = self.core.dynamics.step(self.state, inputs, self.core.dt_s)
        self.k += 1
        self.stats['steps'] = self.k
        if (self.k * self.step_ns) * 1e-9 > self.duration_s + 1e-9:
            if not self.finished:
                self.get_logger().info(f'simulator: duration {self.duration_s} s reached; stopping')
            self.finished = True
            return
        self.publish_step()

    def on_thrust(self, msg: WrenchStamped) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='thrust')
        u_c, m_c = codec.wrench_to_thrust(msg.wrench.force.x, msg.wrench.torque.z)
        finite_values('thrust', (u_c, m_c), limit=MAX_THRUST_N)
        if t_ns != self.t_ns:
            raise BadMessage(f'thrust stamped {t_ns * 1e-9:.3f} s, current step is {self.t_ns * 1e-9:.3f} s'
                             + (' (stale)' if t_ns < self.t_ns else ' (from the future)'))
        if self.received_for_k is not None:
            raise BadMessage('second thrust command for the same step')
        inputs = thrusts_from_force_moment(u_c_n=u_c, m_c_nm=m_c,
                                           half_gauge_b_m=self.core.dynamics.rover.half_gauge_b_m)
        self.received_for_k = inputs
        if self.published_at is not None:
            lat = time.monotonic() - self.published_at
            if len(self.stats['latencies_s']) < 200_000:
                self.stats['latencies_s'].append(lat)
        if self.mode == 'lockstep' and not self.finished:
            self.advance(inputs)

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
        self.stats['barrier_wait_s'] = time.monotonic() - self.start_wall
        self.stats['barrier_missing'] = missing
        if missing or self.thrust_sub.get_publisher_count() == 0:
            self.get_logger().warning(
                f'start barrier incomplete after {self.stats["barrier_wait_s"]:.1f} s '
                f'(not ready: {", ".join(missing) or "no /control/thrust publisher"}); '
                f'starting anyway')
        self.publish_step()

    def on_lockstep_timer(self) -> None:
        if self.finished:
            return
        now = time.monotonic()
        if not self.started:
            timeout = self.values['startup_timeout_s']
            if self._graph_ready() or now - self.start_wall > timeout:
                self._start()
            return
        # The command of step 0 may take as long as a multi-process graph's first step, so it
        # gets the start-up timeout.
        limit = self.values['command_timeout_s']
        if self.k == 0:
            limit = max(limit, self.values['startup_timeout_s'])
        if self.waiting_since is not None and now - self.waiting_since > limit:
            self.stats['timeouts'] += 1
            self.get_logger().warning(
                f'no command for t={self.t_ns * 1e-9:.2f} s after {limit} s; '
                f'holding the last command ({self.stats["timeouts"]} timeouts)')
            self.advance(self.command)

    def on_realtime_tick(self) -> None:
        if self.finished:
            return
        if not self.started:
            if self._graph_ready() or time.monotonic() - self.start_wall > self.values['startup_timeout_s']:
                self._start()
            return
        if self.k == 0 and self.received_for_k is None and \
                time.monotonic() - self.start_wall <= self.values['startup_timeout_s']:
            # The wall clock starts with the first command: before it, the graph is still
            # discovering itself (multi-process), which is not a late command.
            return
        if self.received_for_k is None:
            self.stats['late_commands'] += 1
            self.warn_limited('late', f'command for t={self.t_ns * 1e-9:.2f} s is late; holding the last one '
                                      f'({self.stats["late_commands"]} late)')
            self.advance(self.command)
        else:
            self.advance(self.received_for_k)

    def write_stats(self) -> None:
        path = self.values['stats_file']
        if path:
            with open(path, 'w') as fh:
                json.dump(self.stats, fh)

    def destroy_node(self) -> None:
        try:
            self.write_stats()
        finally:
            super().destroy_node()


def main(args: list[str] | None = None) -> int:
    return run_node(SimulatorNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
