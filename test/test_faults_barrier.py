"""Issue 9, the start barrier: step 0 waits for every node named in start_barrier_nodes.

The simulator takes step 0 only once every node named in its start_barrier_nodes has
announced (rover_common.ros.ReadyAnnouncer) that its subscriptions are matched; a recorder
announces once every topic it records is matched.
"""
from __future__ import annotations

import time
from typing import Any

import rclpy
from geometry_msgs.msg import WrenchStamped
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter

from rover_common.names import parse_names
from rover_common.ros import STEP_QOS, ReadyAnnouncer, StartBarrier, all_matched


def _spin(ex: Any, until: Any, timeout_s: float) -> bool:
    end = time.monotonic() + timeout_s
    while time.monotonic() < end:
        ex.spin_once(timeout_sec=0.02)
        if until():
            return True
    return until()


def test_parse_names() -> None:
    assert parse_names(' a, b,,c ') == ['a', 'b', 'c'] and parse_names('') == []


def test_simulator_waits_for_every_named_node() -> None:
    from rover_sim.simulator_node import SimulatorNode
    ctx = Context()
    rclpy.init(context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    sim = SimulatorNode(context=ctx, parameter_overrides=[
        Parameter('start_barrier_nodes', value='late_one, other'),
        Parameter('startup_timeout_s', value=30.0)])
    helper = rclpy.create_node('helper', context=ctx)
    helper.create_publisher(WrenchStamped, '/control/thrust', STEP_QOS)  # a controller exists
    gate = {'late_one': False, 'other': False}
    for name in gate:
        ReadyAnnouncer(helper, name, lambda n=name: gate[n])
    for n in (sim, helper):
        ex.add_node(n)
    try:
        assert not _spin(ex, lambda: sim.started, 1.0)
        assert sim.barrier.missing() == ['late_one', 'other']
        assert sim.stats()['published_steps'] == 0
        gate['other'] = True
        assert _spin(ex, lambda: sim.barrier.missing() == ['late_one'], 5.0)
        assert not sim.started
        gate['late_one'] = True
        assert _spin(ex, lambda: sim.started, 5.0)
        assert sim.stats()['published_steps'] == 1 and sim.stats()['barrier_missing'] == []
    finally:
        for n in (sim, helper):
            n.destroy_node()
        rclpy.try_shutdown(context=ctx)


def test_all_matched_needs_a_publisher_on_every_subscription() -> None:
    ctx = Context()
    rclpy.init(context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    node = rclpy.create_node('reader', context=ctx)
    try:
        assert not all_matched(node.subscriptions)  # nothing to match is not "ready"
        node.create_subscription(WrenchStamped, '/barrier_test/a', lambda m: None, STEP_QOS)
        ex.add_node(node)
        assert not _spin(ex, lambda: all_matched(node.subscriptions), 0.5)
        node.create_publisher(WrenchStamped, '/barrier_test/a', STEP_QOS)
        assert _spin(ex, lambda: all_matched(node.subscriptions), 5.0)
        barrier = StartBarrier(node, [])
        assert barrier.missing() == []  # an empty barrier never waits
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
