"""Each node alone in a fresh rclpy context publishes what its core computes.

Test publishers feed it hand-made messages; what it publishes is compared with its core called
directly (same inputs, same seeded rng).

Waits are bounded: the executor is spun with spin_once(timeout_sec=0.05) until a condition
or a monotonic deadline; negative checks spin a fixed short window.
"""
from __future__ import annotations

import math
import subprocess
import sys
from typing import Any, Iterator

import pytest
from rclpy.parameter import Parameter
from rclpy.parameter_client import AsyncParameterClient
from rosgraph_msgs.msg import Clock

from support.ros_harness import (Driver, Harness, clock_msg, node_cases, t_ns, thrust_payload,
                                 truth_payload)
from rover_common.params import ParamError
from rover_common.ros import CLOCK_QOS

CASES = node_cases()


@pytest.fixture
def ros() -> Iterator[Harness]:
    h = Harness()
    try:
        yield h
    finally:
        h.close()


@pytest.fixture
def drivers() -> Iterator[list[Driver]]:
    made: list[Driver] = []
    try:
        yield made
    finally:
        for d in made:
            d.close()


def _driver(drivers: list[Driver], name: str, **kwargs: Any) -> Driver:
    d = Driver(CASES[name], **kwargs)
    drivers.append(d)
    return d


def set_params(h: Harness, node_name: str, params: dict[str, Any]) -> list[Any]:
    """Set parameters through the node's parameter service, as `ros2 param set` does."""
    client = AsyncParameterClient(h.probe, node_name)
    assert client.wait_for_services(timeout_sec=15.0), \
        f'{node_name} parameter services not available'
    future = client.set_parameters([Parameter(k, value=v) for k, v in params.items()])
    assert h.spin_until(future.done), 'set_parameters did not complete'
    return list(future.result().results)


# -- each node equals its core ---------------------------------------------------------------
@pytest.mark.parametrize('name', list(CASES))
def test_node_output_equals_core(drivers: list[Driver], name: str) -> None:
    d = _driver(drivers, name)
    for k in range(8):
        d.step(k)
    assert not any(d.node.dropped.values()), d.node.dropped


def test_sensor_publishes_empty_array_when_nothing_in_view(drivers: list[Driver]) -> None:
    d = _driver(drivers, 'range_bearing_sensor')
    d.step(0)
    x, y, _ = truth_payload(1)
    d.step(1, {'/rover/ground_truth': (x, y, math.pi)})  # facing away from every landmark
    assert d.outputs_at(1)['/rover/landmark_detections'][0].poses == []
    d.step(2)


def test_slam_accepts_empty_detections(drivers: list[Driver]) -> None:
    d = _driver(drivers, 'ekf_slam')
    d.step(0)
    d.step(1, {'/rover/landmark_detections': []})
    d.step(2)
    assert not any(d.node.dropped.values())


# -- simulator clock modes -------------------------------------------------------------------
def test_simulator_lockstep_waits_for_thrust_stamped_t0(ros: Harness,
                                                        drivers: list[Driver]) -> None:
    clock = ros.collect('/clock', Clock, CLOCK_QOS)
    d = _driver(drivers, 'simulator', harness=ros, params={'duration_s': 0.18})  # checks step 0
    ros.spin_for(0.5)  # without a command, no step 1 (command timeout is 300 s here)
    assert not any(d.outputs_at(0).values()), 'simulator stepped without a command'
    d.step(0)  # thrust stamped t0 -> step 1 equals CrawlerDynamics.step
    d.step(1)  # -> step 2 = duration
    d.send(2, '/control/thrust')
    ros.spin_until(lambda: d.node.finished, 5.0)
    ros.spin_for(0.2)
    assert d.node.finished and not any(d.outputs_at(2).values()), 'stepped past duration_s'
    stamps = [m.clock.sec * 10**9 + m.clock.nanosec for m in clock]
    # /clock is volatile: step 0's may precede the match; then one per step, in order
    assert (stamps[-2:] == [t_ns(1), t_ns(2)]
            and stamps in ([t_ns(0)] + stamps[-2:], stamps[-2:])), stamps


def test_simulator_lockstep_command_timeout_holds_last_command(drivers: list[Driver]) -> None:
    d = _driver(drivers, 'simulator', params={'command_timeout_s': 0.3})
    d.step(0)  # step 1
    # no thrust for step 1: after the timeout, step 2 with the held command
    got = d.wait_outputs(1)
    assert d.node.stats()['timeouts'] >= 1
    expected = d.ref.expected(1, {'/control/thrust': thrust_payload(0)})
    assert CASES['simulator'].outputs['/rover/ground_truth'][1](got['/rover/ground_truth'][0]) == \
        expected['/rover/ground_truth']


def test_simulator_realtime_steps_on_wall_clock(drivers: list[Driver]) -> None:
    # The wall clock starts with the first command, or after startup_timeout_s without one.
    d = _driver(drivers, 'simulator', params={'clock_mode': 'realtime', 'startup_timeout_s': 0.3})
    d.wait_outputs(2, timeout_s=10.0)  # steps 1..3 without any command
    assert d.node.stats()['late_commands'] >= 2


# -- use_sim_time ------------------------------------------------------------------------
@pytest.mark.parametrize('name', [n for n in CASES if n != 'simulator'])
def test_use_sim_time_follows_clock(ros: Harness, name: str) -> None:
    node = ros.start(CASES[name].cls, use_sim_time=True)
    pub = ros.publisher('/clock', Clock, CLOCK_QOS)
    ros.wait_matched(['/clock'])
    for ns in (12_345_000_000, 12_435_000_000):
        def follows(ns: int = ns) -> bool:
            pub.publish(clock_msg(ns))
            return node.get_clock().now().nanoseconds == ns
        assert ros.spin_until(follows, 10.0), \
            f'{name} clock at {node.get_clock().now()}, expected {ns} ns'
    assert node.get_clock().ros_time_is_active


def test_simulator_with_use_sim_time_still_steps(drivers: list[Driver]) -> None:
    d = _driver(drivers, 'simulator', params={'use_sim_time': True})
    d.step(0)
    d.step(1)
    assert d.h.spin_until(lambda: d.node.get_clock().now().nanoseconds == t_ns(2), 5.0)


# -- parameters ----------------------------------------------------------------------------
@pytest.mark.parametrize('name,params', [
    ('simulator', {'clock_mode': 'bogus'}),
    ('simulator', {'dt_s': -0.09}),
    ('simulator', {'scenario_file': '/nonexistent/scenario.yaml'}),
    ('simulator', {'mass_kg': 'heavy'}),
    ('range_bearing_sensor', {'max_range_m': -1.0}),
    ('range_bearing_sensor', {'landmarks': [1.0, 2.0, 3.0]}),
    ('dac_observer', {'observer_q': [1.0, 2.0]}),
    ('ekf_slam', {'initial_pose': [1.0, 2.0]}),
    ('potential_guidance', {'avoidance_mode': 'zigzag'}),
    ('di_controller', {'lqr_r': -1.0}),
    ('di_controller', {'lqr_q': [1.0, 2.0, 3.0]}),
    ('di_controller', {'mass_kg': 1}),  # an integer where a double is declared
])
def test_invalid_parameter_at_startup_refuses_to_start(ros: Harness, name: str,
                                                       params: dict[str, Any]) -> None:
    with pytest.raises((ParamError, ValueError)):
        ros.start(CASES[name].cls, **params)


def test_invalid_parameter_process_exits_with_message() -> None:
    proc = subprocess.run([sys.executable, '-m', 'rover_control.controller_node', '--ros-args',
                           '-p', 'lqr_r:=-1.0'], capture_output=True, text=True, timeout=60)
    assert proc.returncode == 2, proc.stderr
    assert 'invalid parameters' in proc.stderr and 'lqr_r' in proc.stderr
    assert 'Traceback' not in proc.stderr


@pytest.mark.parametrize('params,words', [
    ({'lqr_r': -1.0}, ('lqr_r',)),
    ({'lqr_q': [1.0]}, ('lqr_q',)),
    ({'max_track_thrust_n': 'lots'}, ('type',)),  # rclpy's own type check
])
def test_invalid_set_rejected_with_reason_node_keeps_working(drivers: list[Driver],
                                                             params: dict[str, Any],
                                                             words: tuple[str, ...]) -> None:
    d = _driver(drivers, 'di_controller')
    d.step(0)
    results = set_params(d.h, 'di_controller', params)
    assert len(results) == 1 and not results[0].successful
    assert all(w in results[0].reason for w in words), results[0].reason
    for name in params:
        assert d.node.get_parameter(name).value != params[name]
    d.step(1)  # still the original gains (the reference was built with them)
    d.step(2)


def test_valid_live_set_accepted(drivers: list[Driver]) -> None:
    from support.ros_harness import ControllerReference
    d = _driver(drivers, 'di_controller')
    d.step(0)
    results = set_params(d.h, 'di_controller', {'lqr_r': 2.0, 'max_track_thrust_n': 0.4})
    assert all(r.successful for r in results), [r.reason for r in results]
    assert d.node.get_parameter('lqr_r').value == 2.0
    d.ref = ControllerReference({'lqr_r': 2.0, 'max_track_thrust_n': 0.4})
    d.step(1)
    d.step(2)


def test_observer_live_threshold_is_applied(drivers: list[Driver]) -> None:
    d = _driver(drivers, 'dac_observer')
    d.step(0)
    results = set_params(d.h, 'dac_observer',
                         {'threshold_on_mps2': 0.6, 'threshold_off_mps2': 0.5})
    assert all(r.successful for r in results), [r.reason for r in results]
    d.ref.values.update(threshold_on_mps2=0.6, threshold_off_mps2=0.5)
    d.ref.stepper.reconfigure(d.ref.values)
    d.step(1)
    assert d.outputs_at(1)['/observer/rough_terrain'][0].vector.z == 0.6


@pytest.mark.parametrize('name,params', [
    ('di_controller', {'mass_kg': 1.0}),
    ('simulator', {'clock_mode': 'realtime'}),
    ('range_bearing_sensor', {'max_range_m': 2.0}),
    ('potential_guidance', {'goal': [1.0, 1.0]}),
])
def test_non_live_set_while_running_rejected(drivers: list[Driver], name: str,
                                             params: dict[str, Any]) -> None:
    d = _driver(drivers, name)
    d.step(0)
    results = set_params(d.h, name, params)
    assert len(results) == 1 and not results[0].successful
    (param,) = params
    assert 'cannot change while the node is running' in results[0].reason, results[0].reason
    assert param in results[0].reason and 'restart' in results[0].reason
    assert d.node.get_parameter(param).value != params[param]
    d.step(1)
