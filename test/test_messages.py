"""Per-topic codecs (rover_common.messages): the one place sign conventions live."""
from __future__ import annotations

import math

import pytest
from rclpy.serialization import deserialize_message, serialize_message

from rover_common import codec, graph, messages
from rover_common.messages import (CODECS, BadMessage, Disturbance, Odometry, Pose2D,
                                   RoughTerrain, SlamPose, Thrust, TruthTwist, Velocity)
from rover_common.ros import message_class

T = 123 * 90_000_000
COV = (1e-4, 2e-6, -3e-6, 4e-4, 5e-6, 6e-5)
VALUES = {
    'clock': None,
    'ground_truth': Pose2D(1.0, -2.5, 3.0),
    'ground_truth_twist': TruthTwist(0.05, -0.1),
    'odometry': Odometry(0.049, 0.01),
    'landmark_detections': ((1.5, 0.3), (2.0, -1.2)),
    'disturbance': Disturbance(-0.3, 0.02),
    'rough_terrain': RoughTerrain(True, 0.3, 0.25),
    'slam_pose': SlamPose(Pose2D(0.9, 3.1, -0.2), COV),
    'slam_landmarks': ((2.0, 2.2), (3.0, 4.4)),
    'setpoint': Pose2D(1.1, 3.2, 0.7),
    'velocity': Velocity(0.04, -0.01),
    'hazards': ((2.1, 3.0),),
    'thrust': Thrust(0.2, -0.01),
}


def test_every_topic_but_the_viewers_and_the_barrier_has_a_codec() -> None:
    want = {k for k, t in graph.TOPICS.items()
            if not t.type.startswith(('visualization_msgs', 'std_msgs'))}
    assert set(CODECS) == want == set(VALUES)


@pytest.mark.parametrize('key', sorted(VALUES))
def test_encode_is_what_rclpy_reads(key: str) -> None:
    topic = graph.topic(key)
    data = CODECS[key].encode(T, VALUES[key])
    msg = deserialize_message(data, message_class(topic.type))
    stamp = msg.clock if key == 'clock' else msg.header.stamp
    assert codec.stamp_to_ns(stamp.sec, stamp.nanosec) == T
    if topic.frame_id is not None:
        assert msg.header.frame_id == topic.frame_id
    # rclpy's own bytes of that message decode to the same value
    assert CODECS[key].decode(serialize_message(msg)) == CODECS[key].decode(data)


def test_sign_conventions_by_hand() -> None:
    msg = deserialize_message(CODECS['thrust'].encode(T, Thrust(0.2, 0.05)),
                              message_class('geometry_msgs/msg/WrenchStamped'))
    assert msg.wrench.force.x == 0.2 and msg.wrench.torque.z == -0.05  # eq. 2: M_c = -tau_z
    msg = deserialize_message(CODECS['ground_truth'].encode(T, Pose2D(0.0, 0.0, math.pi / 2)),
                              message_class('geometry_msgs/msg/PoseStamped'))
    o = msg.pose.orientation
    assert (o.x, o.y) == (0.0, 0.0) and o.z == pytest.approx(math.sqrt(0.5)) and o.w > 0.0
    msg = deserialize_message(CODECS['landmark_detections'].encode(T, ((2.0, math.pi / 2),)),
                              message_class('geometry_msgs/msg/PoseArray'))
    p = msg.poses[0].position
    assert p.x == pytest.approx(0.0, abs=1e-15) and p.y == 2.0 and msg.poses[0].orientation.w == 1
    msg = deserialize_message(CODECS['slam_pose'].encode(T, VALUES['slam_pose']),
                              message_class('geometry_msgs/msg/PoseWithCovarianceStamped'))
    c = msg.pose.covariance
    assert (c[0], c[1], c[5], c[7], c[11], c[35]) == COV
    assert (c[6], c[30], c[31]) == (COV[1], COV[2], COV[4]) and sum(map(abs, c)) == \
        pytest.approx(sum(map(abs, COV)) + abs(COV[1]) + abs(COV[2]) + abs(COV[4]))


def test_roundtrip_is_what_the_old_node_conversions_gave() -> None:
    pose = messages.roundtrip('ground_truth', T, Pose2D(1.0, 2.0, 3.1))
    assert pose == Pose2D(1.0, 2.0, codec.yaw_through_quaternion(3.1))
    rb = messages.roundtrip('landmark_detections', T, ((1.5, 0.3),))
    assert rb == (codec.range_bearing_through_point(1.5, 0.3),)
    assert messages.roundtrip('thrust', T, Thrust(0.2, -0.01)) == Thrust(0.2, -0.01)
    assert messages.roundtrip('velocity', T, Velocity(0.0, 0.0)).hold


@pytest.mark.parametrize('key, value, text', [
    ('odometry', Odometry(101.0, 0.0), 'absurd'),
    ('odometry', Odometry(math.nan, 0.0), 'non-finite'),
    ('thrust', Thrust(0.0, 1e3), 'absurd'),
    ('landmark_detections', ((0.0, 0.0),), 'zero range'),
    ('rough_terrain', RoughTerrain(True, math.inf, 0.1), 'non-finite'),
])
def test_bad_values_are_refused_with_the_reason(key: str, value: object, text: str) -> None:
    data = CODECS[key].encode(T, value)
    with pytest.raises(BadMessage, match=text):
        CODECS[key].decode(data)


def test_bad_frame_quaternion_and_bytes_are_refused() -> None:
    msg = deserialize_message(CODECS['setpoint'].encode(T, Pose2D(0.0, 0.0, 0.0)),
                              message_class('geometry_msgs/msg/PoseStamped'))
    msg.header.frame_id = 'odom'
    with pytest.raises(BadMessage, match="frame_id 'odom', expected 'map'"):
        CODECS['setpoint'].decode(serialize_message(msg))
    msg.header.frame_id = 'map'
    msg.pose.orientation.w = 2.0
    with pytest.raises(BadMessage, match='unit quaternion'):
        CODECS['setpoint'].decode(serialize_message(msg))
    with pytest.raises(BadMessage, match='setpoint'):
        CODECS['setpoint'].decode(b'\x00\x01\x00\x00\x01')
    msg = deserialize_message(CODECS['rough_terrain'].encode(T, RoughTerrain(False, 0.1, 0.2)),
                              message_class('geometry_msgs/msg/Vector3Stamped'))
    msg.vector.x = 0.5
    with pytest.raises(BadMessage, match='0 or 1'):
        CODECS['rough_terrain'].decode(serialize_message(msg))
