"""In-process recording through DDS: values survive the round trip, metadata as rosbag2."""

from __future__ import annotations

import uuid
from pathlib import Path
from typing import Any, Iterator

import pytest
from geometry_msgs.msg import Pose, PoseArray, PoseStamped, TwistStamped, WrenchStamped
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rclpy.qos import QoSProfile, ReliabilityPolicy
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String

from rover_bag.reader import BagReader, decode
from rover_bag.recorder import Recorder, RecorderOptions
from rover_bag.schema import type_hash
from support.bag_fixtures import RosTestEnv, ros_test_env
from rover_bag.writer import WriterOptions

N = 5


@pytest.fixture
def env() -> Iterator[RosTestEnv]:
    with ros_test_env() as e:
        yield e


def _prefix() -> str:
    return f'/t{uuid.uuid4().hex[:8]}'


def _messages(i: int) -> dict[str, Any]:
    pose = PoseStamped()
    pose.header.stamp.sec, pose.header.stamp.nanosec = 1000 + i, 123_456_789
    pose.header.frame_id = f'map_{i}'
    pose.pose.position.x, pose.pose.position.y, pose.pose.position.z = 1.5 * i, -2.25, 1e-9 * i
    pose.pose.orientation.z, pose.pose.orientation.w = 0.6, 0.8
    wrench = WrenchStamped()
    wrench.header.frame_id = 'base_link'
    wrench.header.stamp.sec = i
    wrench.wrench.force.x, wrench.wrench.torque.z = 10.0 + i, -3.5 * i
    twist = TwistStamped()
    twist.header.frame_id = 'odom'
    twist.twist.linear.x, twist.twist.angular.z = 0.25 * i, 0.125
    poses = PoseArray()
    poses.header.frame_id = 'world'
    poses.poses = [Pose() for _ in range(i + 1)]
    for k, p in enumerate(poses.poses):
        p.position.x, p.orientation.w = float(k), 1.0
    clock = Clock()
    clock.clock.sec, clock.clock.nanosec = 42 + i, 999_999_999
    return {'pose': pose, 'wrench': wrench, 'twist': twist, 'poses': poses, 'clock': clock}


def _assert_same(ros_msg: Any, decoded: Any, where: str = '') -> None:
    """Compare an rclpy message with an mcap_ros2-decoded one, field by field."""
    if hasattr(ros_msg, 'get_fields_and_field_types'):
        for name in ros_msg.get_fields_and_field_types():
            _assert_same(getattr(ros_msg, name), getattr(decoded, name), f'{where}.{name}')
    elif isinstance(ros_msg, (list, tuple)):
        assert len(ros_msg) == len(decoded), where
        for k, (a, b) in enumerate(zip(ros_msg, decoded)):
            _assert_same(a, b, f'{where}[{k}]')
    else:
        assert ros_msg == decoded, where


def test_round_trip_values_and_metadata(env: RosTestEnv, tmp_path: Path) -> None:
    prefix = _prefix()
    types = {'pose': PoseStamped, 'wrench': WrenchStamped, 'twist': TwistStamped,
             'poses': PoseArray, 'clock': Clock}
    topics = {key: f'{prefix}/{key}' for key in types}
    pub_node = env.node('bag_test_pub')
    pubs = {key: pub_node.create_publisher(t, topics[key], 10) for key, t in types.items()}
    path = tmp_path / 'rt.mcap'
    # types given explicitly -> subscribed at once (launcher style)
    rec = Recorder.create(path, {topics[k]: t for k, t in types.items()}, context=env.context)
    env.executor.add_node(rec.node)
    try:
        assert env.spin_until(lambda: all(p.get_subscription_count() > 0 for p in pubs.values()),
                              10.0)
        sent = [_messages(i) for i in range(N)]
        for batch in sent:
            for key, msg in batch.items():
                pubs[key].publish(msg)
        assert env.spin_until(lambda: all(v == N for v in rec.counts().values()), 10.0), \
            rec.counts()
        assert rec.counts() == {t: N for t in topics.values()}
    finally:
        rec.close()
    assert rec.node not in env.executor.get_nodes()

    # independent decoder: mcap's reader + mcap_ros2
    with open(path, 'rb') as f:
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        got: dict[str, list[Any]] = {k: [] for k in types}
        key_of = {v: k for k, v in topics.items()}
        log_times = []
        for schema, channel, message, decoded in reader.iter_decoded_messages():
            key = key_of[channel.topic]
            got[key].append(decoded)
            assert (
                schema.name == f'{types[key].__module__.split(".")[0]}/msg/{types[key].__name__}'
            )
            assert 0 < message.publish_time <= message.log_time
            log_times.append(message.log_time)
        channels = {c.topic: c for c in reader.get_summary().channels.values()}
    assert log_times == sorted(log_times)
    for key in types:
        assert len(got[key]) == N, key
        for i in range(N):
            _assert_same(sent[i][key], got[key][i], f'{key}[{i}]')
    for key, topic in topics.items():
        meta = channels[topic].metadata
        type_name = f'{types[key].__module__.split(".")[0]}/msg/{types[key].__name__}'
        assert meta['topic_type_hash'] == type_hash(type_name)  # publisher's hash == JSON hash
        assert 'reliability: reliable' in meta['offered_qos_profiles']

    # our reader + rclpy decoding agree, and the rosbag2 metadata record counts match
    with BagReader(path) as bag:
        assert bag.info.message_count == N * len(types)
        assert {t.name: t.message_count for t in bag.info.topics} == {
            t: N for t in topics.values()
        }
        md = bag.info.rosbag2_metadata
        assert md is not None and md['message_count'] == N * len(types)
        assert [decode(m) for m in bag.messages([topics['pose']])] == [s['pose'] for s in sent]


def test_discovers_all_topics_and_adapts_qos(env: RosTestEnv, tmp_path: Path) -> None:
    prefix = _prefix()
    path = tmp_path / 'all.mcap'
    rec = Recorder.create(path, context=env.context,
                          options=RecorderOptions(all_topics=True, discovery_period_s=0.1,
                                                  writer=WriterOptions(chunk_size=4096)))
    env.executor.add_node(rec.node)
    try:
        node = env.node('bag_test_late_pub')
        best_effort = QoSProfile(depth=5, reliability=ReliabilityPolicy.BEST_EFFORT)
        pub = node.create_publisher(String, f'{prefix}/late', best_effort)
        assert env.spin_until(lambda: pub.get_subscription_count() > 0, 10.0)
        count = 0

        def published_enough() -> bool:
            nonlocal count
            pub.publish(String(data=f'm{count}'))
            count += 1
            return rec.counts().get(f'{prefix}/late', 0) >= 10

        assert env.spin_until(published_enough, 10.0)
        assert rec.topics()[f'{prefix}/late'] == 'std_msgs/msg/String'
    finally:
        rec.close()
    with BagReader(path) as bag:
        late = bag.info.topic(f'{prefix}/late')
        assert late.message_count >= 10
        assert [p.reliability for p in late.offered_qos_profiles] == ['best_effort']
        texts = [decode(m).data for m in bag.messages([late.name])]
    seq = [int(t[1:]) for t in texts]
    assert seq == sorted(set(seq))  # in order, no duplicates (best effort may drop)


def test_background_spinning_recorder_api(env: RosTestEnv, tmp_path: Path) -> None:
    """The launcher's in-process use: own node + own thread, counts(), close()."""
    topic = f'{_prefix()}/bg'
    path = tmp_path / 'bg.mcap'
    rec = Recorder.create(path, [f'{topic}:std_msgs/msg/String'], context=env.context,
                          node_name='bag_test_bg_recorder')
    rec.spin_in_background()
    pub = env.node('bag_test_bg_pub').create_publisher(String, topic, 10)
    try:
        assert env.spin_until(lambda: pub.get_subscription_count() > 0, 10.0)
        for i in range(20):
            pub.publish(String(data=str(i)))
        assert env.spin_until(lambda: rec.counts() == {topic: 20}, 10.0), rec.counts()
    finally:
        rec.close()
    rec.close()  # idempotent
    with BagReader(path) as bag:
        assert [decode(m).data for m in bag.messages()] == [str(i) for i in range(20)]


def test_close_writes_what_was_delivered_but_not_yet_taken(env: RosTestEnv,
                                                           tmp_path: Path) -> None:
    """A recorder closed before it spun again still writes the messages DDS already holds."""
    topic = f'{_prefix()}/clock'
    pub = env.node('bag_test_pub').create_publisher(Clock, topic, 10)
    seen: list[Clock] = []
    env.node('bag_test_probe').create_subscription(Clock, topic, seen.append, 10)
    path = tmp_path / 'pending.mcap'
    rec = Recorder.create(path, {topic: Clock}, context=env.context)  # never spun
    try:
        assert env.spin_until(lambda: pub.get_subscription_count() == 2, 10.0)
        for i in range(N):
            msg = Clock()
            msg.clock.sec = i
            pub.publish(msg)
        assert env.spin_until(lambda: len(seen) == N, 10.0)  # delivered to this process
        assert rec.counts() == {topic: 0}
    finally:
        rec.close()
    assert rec.counts() == {topic: N}
    with BagReader(path) as bag:
        assert [decode(m).clock.sec for m in bag.messages([topic])] == list(range(N))
