"""Issue 9: the controller's safety watchdog.

Issue 9, the controller's safety watchdog: stale inputs -> zero thrust (warned once), once per
clock step; fresh inputs -> control resumes. Off (0) by default; lockstep waits instead.
"""
from __future__ import annotations

import time
from typing import Any, Iterator

import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter

from rover_bringup.replay_offline import spin_until
from rover_common import graph
from rover_common.messages import (CODECS, Disturbance, Odometry, Pose2D, SlamPose, Velocity)
from rover_common.ros import QOS, message_class

DT_NS = 90_000_000
STALE_S = 3 * 0.09 + 0.05  # longer than 3 periods of dt_s = 0.09 s
INPUTS = {'slam_pose': SlamPose(Pose2D(1.0, 3.0, 0.0), (0.0,) * 6),
          'setpoint': Pose2D(1.5, 3.2, 0.3), 'velocity': Velocity(0.05, 0.01),
          'disturbance': Disturbance(0.0, 0.0), 'odometry': Odometry(0.02, 0.0)}


class Rig:
    """The controller node with a feeder: /clock and its inputs in, its commands out."""

    def __init__(self, params: list[Parameter]) -> None:
        from rover_control.controller_node import ControllerNode
        self.ctx = Context()
        rclpy.init(context=self.ctx)
        self.node = ControllerNode(context=self.ctx, parameter_overrides=params)
        self.feeder = rclpy.create_node('watchdog_feeder', context=self.ctx)
        self.pubs = {k: self.feeder.create_publisher(message_class(graph.topic(k).type),
                                                     graph.topic(k).name,
                                                     QOS[graph.topic(k).qos][0])
                     for k in ('clock', *INPUTS)}
        self.sent: list[tuple[int, float, float]] = []
        t = graph.topic('thrust')
        self.sub = self.feeder.create_subscription(message_class(t.type), t.name,
                                                   self._on_thrust, QOS[t.qos][1], raw=True)
        self.ex = SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)
        self.ex.add_node(self.feeder)
        assert self.spin(lambda: all(p.get_subscription_count() >= 1
                                     for p in self.pubs.values())
                         and self.sub.get_publisher_count() >= 1)

    def _on_thrust(self, data: bytes) -> None:
        stamp, thrust = CODECS['thrust'].decode(data)
        self.sent.append((stamp, thrust.u_c_n, thrust.m_c_nm))

    def spin(self, until: Any, timeout_s: float = 10.0) -> bool:
        return spin_until(self.ex, until, timeout_s)

    def idle(self, seconds: float) -> None:
        """Spin for ``seconds`` of wall time (the watchdog runs on the steady clock)."""
        end = time.monotonic() + seconds
        while time.monotonic() < end:
            self.ex.spin_once(timeout_sec=0.01)

    def clock(self, k: int) -> None:
        self.pubs['clock'].publish(CODECS['clock'].encode(k * DT_NS, None))
        assert self.spin(lambda: self.node.clock_ns == k * DT_NS)

    def inputs(self, k: int) -> None:
        for key, value in INPUTS.items():
            self.pubs[key].publish(CODECS[key].encode(k * DT_NS, value))

    def close(self) -> None:
        self.node.destroy_node()
        self.feeder.destroy_node()
        rclpy.try_shutdown(context=self.ctx)


@pytest.fixture
def rig() -> Iterator[Rig]:
    r = Rig([Parameter('watchdog_periods', value=3)])
    yield r
    r.close()


def test_stale_inputs_command_zero_thrust_once_per_step_then_resume(rig: Rig) -> None:
    rig.clock(0)
    rig.inputs(0)
    assert rig.spin(lambda: len(rig.sent) == 1)
    assert rig.sent[0][0] == 0 and rig.sent[0][1] != 0.0  # a moving command
    assert not rig.node.watchdog_tripped
    rig.clock(1)  # no inputs for step 1: they grow stale
    assert rig.spin(lambda: len(rig.sent) == 2)
    assert rig.sent[1] == (DT_NS, 0.0, 0.0) and rig.node.watchdog_tripped
    rig.idle(STALE_S)  # same clock step: no second command
    assert len(rig.sent) == 2
    rig.clock(2)
    assert rig.spin(lambda: len(rig.sent) == 3)
    assert rig.sent[2] == (2 * DT_NS, 0.0, 0.0) and rig.node.watchdog_commands == 2
    # fresh inputs return (step 3's command may still be the watchdog's: it saw the tick
    # first); from then on the controller commands again
    rig.clock(3)
    rig.inputs(3)
    assert rig.spin(lambda: not rig.node.watchdog_tripped)
    rig.clock(4)
    rig.inputs(4)
    assert rig.spin(lambda: any(t == 4 * DT_NS for t, _, _ in rig.sent))
    assert [u for t, u, _ in rig.sent if t == 4 * DT_NS][0] != 0.0
    assert not rig.node.watchdog_tripped


def test_a_step_the_watchdog_commanded_still_gets_its_own_command(rig: Rig) -> None:
    """The zero command does not take the place of a late step's command (a paused node)."""
    rig.clock(0)
    rig.inputs(0)
    assert rig.spin(lambda: len(rig.sent) == 1)
    rig.clock(1)
    assert rig.spin(lambda: len(rig.sent) == 2)  # step 1's inputs are late: the zero
    rig.clock(2)
    assert rig.spin(lambda: len(rig.sent) == 3)
    assert rig.sent[1:] == [(DT_NS, 0.0, 0.0), (2 * DT_NS, 0.0, 0.0)]
    rig.inputs(1)  # the paused node catches up: steps 1 and 2 get their own commands
    rig.inputs(2)
    assert rig.spin(lambda: len(rig.sent) == 5)
    late = rig.sent[3:]
    assert [t for t, _, _ in late] == [DT_NS, 2 * DT_NS]
    assert all(u != 0.0 for _, u, _ in late), late
    assert not rig.node.watchdog_tripped and rig.node.watchdog_commands == 2


def test_watchdog_is_off_by_default() -> None:
    r = Rig([])
    try:
        assert r.node.get_parameter('watchdog_periods').value == 0
        r.clock(0)
        r.inputs(0)
        assert r.spin(lambda: len(r.sent) == 1)
        r.clock(1)
        r.idle(STALE_S)
        assert len(r.sent) == 1
    finally:
        r.close()


def test_the_launcher_turns_the_watchdog_on_in_real_time_only() -> None:
    from rover_bringup.config import RunError, default_config_path
    from rover_common.params import ParamError
    from rover_bringup.launcher import LaunchConfig, node_overrides
    params = str(default_config_path('params.yaml'))
    rt = node_overrides(LaunchConfig(params=params, scenario=None, clock='realtime'))
    assert rt['di_controller']['watchdog_periods'] == 3
    lockstep = node_overrides(LaunchConfig(params=params, scenario=None))
    assert 'watchdog_periods' not in lockstep['di_controller']
    custom = node_overrides(LaunchConfig(params=params, scenario=None, clock='realtime',
                                         overrides={'di_controller': {'watchdog_periods': 5},
                                                    'ekf_slam': {'max_detections_per_scan': 10}}))
    assert custom['di_controller']['watchdog_periods'] == 5
    assert custom['ekf_slam']['max_detections_per_scan'] == 10
    with pytest.raises((RunError, ParamError), match='watchdog_periods'):  # spec or shim
        node_overrides(LaunchConfig(params=params, scenario=None,
                                    overrides={'di_controller': {'watchdog_periods': 1.5}}))
