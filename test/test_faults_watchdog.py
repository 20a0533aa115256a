"""Issue 9, the controller's safety watchdog: stale inputs -> zero thrust (warned once), once per
clock step; fresh inputs -> control resumes. Off (0) by default; lockstep waits instead.
"""
from __future__ import annotations

from typing import Any

import pytest
import rclpy
from rclpy.context import Context
from rclpy.parameter import Parameter
from rosgraph_msgs.msg import Clock

from rover_common import codec

DT_NS = 90_000_000


def _clock(step: int) -> Clock:
    m = Clock()
    m.clock.sec, m.clock.nanosec = codec.ns_to_stamp(step * DT_NS)
    return m


@pytest.fixture
def controller() -> Any:
    from rover_control.controller_node import ControllerNode
    ctx = Context()
    rclpy.init(context=ctx)
    node = ControllerNode(context=ctx,
                          parameter_overrides=[Parameter('watchdog_periods', value=3)])
    sent: list[tuple[int, float, float]] = []
    def publish(m: Any) -> None:
        t = codec.stamp_to_ns(m.header.stamp.sec, m.header.stamp.nanosec)
        sent.append((t, m.wrench.force.x, m.wrench.torque.z))
    node.pub.publish = publish  # type: ignore[method-assign]
    yield node, sent
    node.destroy_node()
    rclpy.try_shutdown(context=ctx)


def _step(node: Any, k: int) -> None:
    t = k * DT_NS
    node._on_clock(_clock(k))
    for topic, value in (('pose', (1.0, 3.0, 0.0)), ('setpoint', (1.5, 3.2, 0.3)),
                         ('velocity', (0.05, 0.01)), ('disturbance', (0.0, 0.0)),
                         ('odometry', (0.02, 0.0))):
        node.offer(topic, t, value)


def test_stale_inputs_command_zero_thrust_once_per_step_then_resume(controller: Any) -> None:
    node, sent = controller
    node.on_watchdog()  # nothing received yet: nothing to guard
    _step(node, 0)
    assert len(sent) == 1 and sent[0][0] == 0 and sent[0][1] != 0.0  # a moving command
    node.on_watchdog()  # fresh
    assert len(sent) == 1 and not node.watchdog_tripped
    node.last_fresh -= 3 * 0.09 + 0.01  # inputs now older than 3 periods
    node._on_clock(_clock(1))
    node.on_watchdog()
    node.on_watchdog()  # same clock step: no second command
    assert sent[1:] == [(DT_NS, 0.0, 0.0)] and node.watchdog_tripped
    node._on_clock(_clock(2))
    node.on_watchdog()
    assert sent[2:] == [(2 * DT_NS, 0.0, 0.0)] and node.watchdog_commands == 2
    _step(node, 3)  # fresh inputs return
    assert not node.watchdog_tripped and sent[3][0] == 3 * DT_NS and sent[3][1] != 0.0


def test_watchdog_is_off_by_default() -> None:
    from rover_control.controller_node import ControllerNode
    ctx = Context()
    rclpy.init(context=ctx)
    node = ControllerNode(context=ctx)
    try:
        assert node.get_parameter('watchdog_periods').value == 0
        sent: list[Any] = []
        node.pub.publish = sent.append  # type: ignore[method-assign]
        _step(node, 0)
        node.last_fresh -= 100.0
        node._on_clock(_clock(1))
        node.on_watchdog()
        assert len(sent) == 1
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)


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
