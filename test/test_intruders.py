"""Foreign publishers on the graph's topics (rover_common.intruders, RoverNode's guard)."""
from __future__ import annotations

import time
from typing import Any, Callable

import pytest
import rclpy
from geometry_msgs.msg import TwistStamped, WrenchStamped
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter

from rover_common import graph
from rover_common.intruders import Endpoint, downstream_of, foreign_publishers, refusing_readers

WAIT_S = 20.0  # bound on a condition wait (discovery), not a timing claim


@pytest.mark.parametrize('endpoints, namespace, expected', [
    ([], '/', []),
    ([Endpoint('intruder', '/')], '/', []),  # one publisher alone: a player or a driver
    ([Endpoint('di_controller', '/'), Endpoint('_ros2cli_123', '/')], '/', ['/_ros2cli_123']),
    ([Endpoint('di_controller', '/'), Endpoint('di_controller', '/')], '/',
     ['/di_controller (the same node name twice)']),
    ([Endpoint('di_controller', '/r1'), Endpoint('di_controller', '/r2')], '/r1',
     ['/r2/di_controller']),
    ([Endpoint('di_controller', '/r1/'), Endpoint('x', '/r1')], 'r1', ['/r1/x']),
])
def test_foreign_publishers_of_the_thrust(endpoints: list[Endpoint], namespace: str,
                                          expected: list[str]) -> None:
    assert foreign_publishers('thrust', endpoints, namespace) == expected


def test_refusing_readers_are_the_readers_of_the_topic_in_refuse_mode() -> None:
    refuse = {n: 'refuse' for n in graph.NODES}
    # the thrust: the simulator (its command) and the observer (eq. (12)'s input) read it
    assert refusing_readers('thrust', refuse) == ['dac_observer', 'simulator']
    assert refusing_readers('thrust', {**refuse, 'dac_observer': 'report'}) == ['simulator']
    assert refusing_readers('thrust', {}) == []  # the default reports, refuses nothing
    # the clock: every node but the simulator reads it
    assert refusing_readers('clock', refuse) == sorted(n for n in graph.NODES
                                                       if n != 'simulator')


def test_downstream_of_follows_the_loop() -> None:
    # every node of the graph is in its loop: whichever refuses a topic, what it publishes
    # feeds every step topic (controller -> thrust -> simulator -> ... -> controller)
    loop = {t for n in graph.NODES.values() for t in n.outputs}
    for name in graph.NODES:
        assert downstream_of([name]) == loop, name
    # no node (a viewer, a name outside the graph): nothing a step waits for
    assert downstream_of([]) == set() == downstream_of(['no_such_node'])


def _spin(ex: Any, until: Callable[[], bool]) -> bool:
    end = time.monotonic() + WAIT_S
    while not until() and time.monotonic() < end:
        ex.spin_once(timeout_sec=0.05)
    return until()


@pytest.fixture
def ctx() -> Any:
    c = Context()
    rclpy.init(context=c)
    yield c
    rclpy.try_shutdown(context=c)


@pytest.mark.parametrize('mode', ['report', 'refuse'])
def test_a_node_names_counts_and_optionally_refuses_a_second_publisher(ctx: Any,
                                                                       mode: str) -> None:
    from rover_observer.observer_node import ObserverNode
    node = ObserverNode(context=ctx, parameter_overrides=[
        Parameter('foreign_publishers', value=mode)])
    sim = rclpy.create_node('simulator', context=ctx)  # the table's owner of the odometry
    intruder = rclpy.create_node('intruder', context=ctx)
    own = sim.create_publisher(TwistStamped, '/rover/odometry', 10)
    ex = SingleThreadedExecutor(context=ctx)
    for n in (node, sim, intruder):
        ex.add_node(n)
    try:
        assert _spin(ex, lambda: own.get_subscription_count() > 0)
        node.check_foreign()
        assert node.foreign == {}  # one publisher: nothing foreign
        fake = intruder.create_publisher(TwistStamped, '/rover/odometry', 10)
        assert _spin(ex, lambda: bool(node.foreign)), 'the intruder was not seen'
        assert node.foreign == {'/rover/odometry': ['/intruder']}
        msg = TwistStamped()
        msg.header.frame_id = 'base_link'
        assert _spin(ex, lambda: fake.publish(msg) or
                     node.foreign_messages.get('/rover/odometry', 0) >= 3)
        stats = node.stats()
        assert stats['foreign_publishers'] == {'/rover/odometry': ['/intruder']}
        dropped = stats['dropped'].get('/rover/odometry', 0)
        assert (dropped >= 3) if mode == 'refuse' else True
        intruder.destroy_publisher(fake)
        assert _spin(ex, lambda: not node.foreign), 'the intruder was not seen to go'
        assert node.stats()['foreign_publishers'] == {'/rover/odometry': ['/intruder']}
    finally:
        ex.shutdown()
        for n in (node, sim, intruder):
            n.destroy_node()


def test_a_lockstep_simulator_ends_the_run_naming_the_intruder(ctx: Any) -> None:
    from rover_sim.simulator_node import SimulatorNode
    sim = SimulatorNode(context=ctx, parameter_overrides=[
        Parameter('start_barrier_nodes', value='')])
    controller = rclpy.create_node('di_controller', context=ctx)
    intruder = rclpy.create_node('_ros2cli_4242', context=ctx)
    controller.create_publisher(WrenchStamped, '/control/thrust', 10)
    ex = SingleThreadedExecutor(context=ctx)
    for n in (sim, controller, intruder):
        ex.add_node(n)
    try:
        assert _spin(ex, lambda: sim.thrust_sub.get_publisher_count() > 0)
        sim.check_foreign()
        assert not sim.run_over
        intruder.create_publisher(WrenchStamped, '/control/thrust', 10)
        assert _spin(ex, lambda: sim.run_over), 'the run did not end'
        assert sim.exit_code == 6 and sim.finished
        assert sim.stats()['foreign_publishers'] == {'/control/thrust': ['/_ros2cli_4242']}
    finally:
        ex.shutdown()
        for n in (sim, controller, intruder):
            n.destroy_node()
