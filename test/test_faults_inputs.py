"""Issue 9, inputs cannot wreck state: a stale, future or oversized input is dropped.

On every input topic of the graph, a message stamped at a future step or at the step already
computed (and, for arrays, one with more entries than the limit) is dropped, and the run's
outputs are bit-identical to the run without it.
"""
from __future__ import annotations

import threading
from pathlib import Path
from typing import Any, Callable

import pytest
import rclpy
from geometry_msgs.msg import (AccelStamped, Pose, PoseArray, PoseStamped,
                               PoseWithCovarianceStamped, TwistStamped, Vector3Stamped,
                               WrenchStamped)
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock

from rover_bringup.config import default_config_path
from rover_bringup.launcher import LaunchConfig, launch
from rover_common import codec
from rover_common.ros import CLOCK_QOS, STEP_QOS, ReadyAnnouncer, all_matched, writers_matched

DT_NS = 90_000_000
INJECT_AT = 10  # clock step at which the fake is published
AHEAD = 2       # steps ahead of the clock it is stamped


def _stamp(msg: Any, step: int, frame: str) -> Any:
    sec, nsec = codec.ns_to_stamp(step * DT_NS)
    msg.header.stamp.sec, msg.header.stamp.nanosec, msg.header.frame_id = sec, nsec, frame
    return msg


def _poses(n: int) -> list[Pose]:
    out = []
    for i in range(n):
        p = Pose()
        p.position.x, p.position.y, p.orientation.w = 0.5 + (i % 7) * 0.1, 0.2, 1.0
        out.append(p)
    return out


def _pose_cov(step: int) -> PoseWithCovarianceStamped:
    m = _stamp(PoseWithCovarianceStamped(), step, 'map')
    m.pose.pose.position.x, m.pose.pose.position.y, m.pose.pose.orientation.w = 5.0, 5.0, 1.0
    return m


def _pose(step: int, x: float = 5.0) -> PoseStamped:
    m = _stamp(PoseStamped(), step, 'map')
    m.pose.position.x, m.pose.position.y, m.pose.orientation.w = x, 5.0, 1.0
    return m


def _twist(step: int, frame: str) -> TwistStamped:
    m = _stamp(TwistStamped(), step, frame)
    m.twist.linear.x, m.twist.linear.y, m.twist.angular.z = 0.5, 0.5, 0.3
    return m


def _thrust(step: int) -> WrenchStamped:
    m = _stamp(WrenchStamped(), step, 'base_link')
    m.wrench.force.x, m.wrench.torque.z = 0.5, 0.1
    return m


def _accel(step: int) -> AccelStamped:
    m = _stamp(AccelStamped(), step, 'base_link')
    m.accel.linear.x, m.accel.angular.z = 3.0, 1.0
    return m


def _rough(step: int) -> Vector3Stamped:
    m = _stamp(Vector3Stamped(), step, 'base_link')
    m.vector.x, m.vector.y, m.vector.z = 1.0, 3.0, 0.4
    return m


def _array(step: int, frame: str, n: int) -> PoseArray:
    m = _stamp(PoseArray(), step, frame)
    m.poses = _poses(n)
    return m


# topic -> (type, [fakes as functions of the clock step k])
FAKES: dict[str, tuple[type, list[Callable[[int], Any]]]] = {
    '/control/thrust': (WrenchStamped, [lambda k: _thrust(k + AHEAD)]),
    '/rover/ground_truth': (PoseStamped, [lambda k: _pose(k + AHEAD)]),
    '/rover/odometry': (TwistStamped, [lambda k: _twist(k + AHEAD, 'base_link')]),
    '/rover/landmark_detections': (PoseArray, [lambda k: _array(k + AHEAD, 'base_link', 3),
                                               lambda k: _array(k + AHEAD + 1, 'base_link', 10000),
                                               lambda k: _array(k, 'base_link', 65)]),
    '/slam/pose': (PoseWithCovarianceStamped, [lambda k: _pose_cov(k + AHEAD)]),
    '/slam/landmarks': (PoseArray, [lambda k: _array(k + AHEAD, 'map', 3),
                                    lambda k: _array(k, 'map', 1001)]),
    '/observer/disturbance': (AccelStamped, [lambda k: _accel(k + AHEAD)]),
    '/observer/rough_terrain': (Vector3Stamped, [lambda k: _rough(k + AHEAD)]),
    '/guidance/setpoint': (PoseStamped, [lambda k: _pose(k + AHEAD)]),
    '/guidance/velocity': (TwistStamped, [lambda k: _twist(k + AHEAD, 'map')]),
}


def _past(fake: Callable[[int], Any]) -> Callable[[int], Any]:
    """Return the same fake, stamped at the step before the clock's (already computed)."""
    def make(k: int) -> Any:
        m = fake(k)
        m.header.stamp.sec, m.header.stamp.nanosec = codec.ns_to_stamp((k - 1) * DT_NS)
        return m
    return make


class Injector:
    """Own context: publishes the fakes on ``topic`` when /clock reaches INJECT_AT."""

    def __init__(self, topic: str, past: bool = False) -> None:
        typ, self.fakes = FAKES[topic]
        if past:
            self.fakes = [_past(f) for f in self.fakes]
        self.ctx = Context()
        rclpy.init(context=self.ctx)
        self.node = rclpy.create_node('fault_injector', context=self.ctx)
        self.pub = self.node.create_publisher(typ, topic, STEP_QOS)
        self.sent = 0
        self.node.create_subscription(Clock, '/clock', self.on_clock, CLOCK_QOS)
        # joins the start barrier (LaunchConfig.wait_for): step 0 waits until it is matched
        # (its fakes reach at least one consumer and the recorder)
        ReadyAnnouncer(self.node, 'fault_injector', lambda: all_matched(self.node.subscriptions)
                       and self.pub.get_subscription_count() >= 2 and writers_matched(self.node))
        self.ex = SingleThreadedExecutor(context=self.ctx)
        self.ex.add_node(self.node)
        self.stop = threading.Event()
        self.thread = threading.Thread(target=self.spin, daemon=True)
        self.thread.start()

    def on_clock(self, msg: Clock) -> None:
        k = round(codec.stamp_to_ns(msg.clock.sec, msg.clock.nanosec) / DT_NS)
        if k == INJECT_AT and not self.sent:
            for fake in self.fakes:
                self.pub.publish(fake(k))
                self.sent += 1

    def spin(self) -> None:
        while not self.stop.is_set():
            self.ex.spin_once(timeout_sec=0.02)

    def close(self) -> None:
        self.stop.set()
        self.thread.join(timeout=5)
        self.node.destroy_node()
        rclpy.try_shutdown(context=self.ctx)


def _run(tmp_path: Path, name: str,
         wait_for: tuple[str, ...] = ()) -> tuple[dict[str, Any], list[dict[str, float]]]:
    import yaml
    doc = yaml.safe_load(default_config_path('scenario_paper.yaml').read_text())
    doc['scenario']['duration_s'] = 2.7  # steps 0..30
    scen = tmp_path / 'short.yaml'
    scen.write_text(yaml.safe_dump(doc))
    return launch(LaunchConfig(params=str(default_config_path('params.yaml')), scenario=str(scen),
                               record=str(tmp_path / f'{name}.mcap'), quiet=True,
                               wall_timeout_s=120.0, wait_for=wait_for))


@pytest.fixture(scope='module')
def reference(tmp_path_factory: pytest.TempPathFactory) -> list[dict[str, float]]:
    summary, rows = _run(tmp_path_factory.mktemp('ref'), 'ref')
    assert summary['graph']['end_reason'] == 'duration' and len(rows) == 31
    return rows


@pytest.mark.parametrize('when', ['future', 'past'])
@pytest.mark.parametrize('topic', sorted(FAKES))
def test_a_fake_input_ends_a_lockstep_run_naming_its_publisher(
        tmp_path: Path, reference: list[dict[str, float]], topic: str, when: str) -> None:
    """A second publisher on a graph topic ends a lockstep run at once (exit 6), named.

    What its fakes would have done is the nodes' stamp checks' business, tested on one node
    below; the run does not wait to find out (rover_common.intruders).
    """
    inj = Injector(topic, past=when == 'past')
    try:
        summary, rows = _run(tmp_path, 'faked', wait_for=('fault_injector',))
    finally:
        inj.close()
    g = summary['graph']
    assert g['end_kind'] == 'foreign' and g['exit_code'] == 6, g['end_reason']
    assert g['failure']['topic'] == topic and '/fault_injector' in g['failure']['publishers']
    assert topic in g['end_reason'] and '/fault_injector' in g['end_reason']
    assert g['foreign_publishers'][topic] == g['failure']['publishers']
    assert rows == reference[:len(rows)]  # what ran before the end is the clean run's


# -- the checks themselves, on one node without DDS traffic ----------------------------------
@pytest.fixture
def ctx() -> Any:
    c = Context()
    rclpy.init(context=c)
    yield c
    rclpy.try_shutdown(context=c)


def _clock(step: int) -> Clock:
    m = Clock()
    m.clock.sec, m.clock.nanosec = codec.ns_to_stamp(step * DT_NS)
    return m


def test_a_stamp_ahead_of_the_clock_waits_for_its_step_and_the_one_in_time_wins(
        ctx: Context) -> None:
    from rclpy.serialization import serialize_message
    from rover_sim.sensor_node import SensorNode
    node = SensorNode(context=ctx)
    published: list[Any] = []
    node.publish = lambda key, data: published.append((key, data))  # type: ignore[method-assign]
    (sub,) = [s for s in node.subscriptions if s.topic_name == '/rover/ground_truth']

    def cb(msg: PoseStamped) -> None:
        sub.callback(serialize_message(msg))  # the raw CDR the node's subscription gets
    try:
        cb(_pose(0))  # before any /clock tick: no step is known, accepted
        node._on_clock(_clock(10))
        cb(_pose(11, x=9.0))  # one step ahead of the clock: held, not taken
        cb(_pose(12))  # held too
        cb(_pose(10 + 10**6))  # absurdly ahead: dropped
        assert node.dropped == {'/rover/ground_truth': 1} and len(published) == 1
        cb(_pose(10))
        assert len(published) == 2
        node._on_clock(_clock(11))
        assert len(published) == 2  # step 11's own message may still come in time
        cb(_pose(11))  # it does: taken, and the early one (a fake, say) dropped
        assert len(published) == 3 and node.dropped['/rover/ground_truth'] == 2
        from rover_common.messages import CODECS
        seen = [CODECS[key].decode(data) for key, data in published]
        assert seen[2][0] == 11 * DT_NS and seen[2][1] == seen[1][1]  # from x = 5, not 9
        node._on_clock(_clock(13))  # the clock passes step 12: its held message is taken
        assert len(published) == 4 and node.dropped['/rover/ground_truth'] == 2
        node._on_clock(_clock(13 + 10**4))  # a /clock jump of 15 min is ignored
        assert node.clock_ns == 13 * DT_NS and node.dropped['/clock'] == 1
    finally:
        node.destroy_node()


@pytest.mark.parametrize('n, dropped', [(64, 0), (65, 0), (20000, 0), (20001, 1)])
def test_more_detections_than_the_message_bound_are_dropped(ctx: Context, n: int,
                                                            dropped: int) -> None:
    from rover_slam.slam_node import SlamNode
    node = SlamNode(context=ctx)
    try:
        assert node.get_parameter('max_detections_in_message').value == 20000
        offered: list[Any] = []
        node.offer = lambda topic, t, value: offered.append(value)  # type: ignore[method-assign]
        node._on_clock(_clock(3))
        sub = next(s for s in node.subscriptions
                   if s.topic_name == '/rover/landmark_detections')
        sub.callback(serialize_message(_array(3, 'base_link', n)))  # raw CDR, as received
        assert node.dropped.get('/rover/landmark_detections', 0) == dropped
        assert len(offered) == 1 - dropped
    finally:
        node.destroy_node()
