"""Per-message cost of rover_common.wire against rclpy (not a test: prints numbers only).

For PoseStamped, PoseArray of 8 planar points and PoseWithCovarianceStamped it times
rclpy build+serialize_message, our encode, rclpy deserialize_message (+ reading the fields
the nodes need) and our decode, and prints microseconds per message and the ratios.

Run: ``source setup.bash && python bench/bench_wire.py [--repeat 5] [--number 20000]``.
"""
from __future__ import annotations

import argparse
import timeit

from geometry_msgs.msg import Pose, PoseArray, PoseStamped, PoseWithCovarianceStamped
from rclpy.serialization import deserialize_message, serialize_message

from rover_common import wire

STAMP_NS = 1_700_000_123_456_789_012
POINTS = [(0.5 * i, -0.25 * i) for i in range(8)]
COV = tuple(float(i) for i in range(36))


def _header(m) -> None:
    m.header.stamp.sec, m.header.stamp.nanosec = divmod(STAMP_NS, 1_000_000_000)
    m.header.frame_id = 'map'


def rclpy_pose_stamped() -> bytes:
    """Build and serialize a PoseStamped with rclpy."""
    m = PoseStamped()
    _header(m)
    p = m.pose
    p.position.x, p.position.y, p.position.z = 1.0, 2.0, 0.0
    p.orientation.z, p.orientation.w = 0.1, 0.99
    return serialize_message(m)


def rclpy_pose_array() -> bytes:
    """Build and serialize a PoseArray of 8 planar points with rclpy."""
    m = PoseArray()
    _header(m)
    poses = []
    for x, y in POINTS:
        p = Pose()
        p.position.x, p.position.y = x, y
        poses.append(p)
    m.poses = poses
    return serialize_message(m)


def rclpy_pose_cov() -> bytes:
    """Build and serialize a PoseWithCovarianceStamped with rclpy."""
    m = PoseWithCovarianceStamped()
    _header(m)
    p = m.pose.pose
    p.position.x, p.position.y = 1.0, 2.0
    p.orientation.z, p.orientation.w = 0.1, 0.99
    m.pose.covariance = COV
    return serialize_message(m)


def rclpy_read_pose_stamped(data: bytes) -> tuple:
    """Deserialize a PoseStamped with rclpy and read its fields."""
    m = deserialize_message(data, PoseStamped)
    p, q = m.pose.position, m.pose.orientation
    return (m.header.stamp.sec, m.header.stamp.nanosec, m.header.frame_id,
            p.x, p.y, p.z, q.x, q.y, q.z, q.w)


def rclpy_read_pose_array(data: bytes) -> list:
    """Deserialize a PoseArray with rclpy and read the planar points."""
    m = deserialize_message(data, PoseArray)
    return [(p.position.x, p.position.y) for p in m.poses]


def rclpy_read_pose_cov(data: bytes) -> tuple:
    """Deserialize a PoseWithCovarianceStamped with rclpy and read pose and covariance."""
    m = deserialize_message(data, PoseWithCovarianceStamped)
    p = m.pose.pose.position
    return (m.header.stamp.sec, p.x, p.y, m.pose.pose.orientation.w, tuple(m.pose.covariance))


CASES = {
    'PoseStamped': (
        rclpy_pose_stamped,
        lambda: wire.encode_pose_stamped(STAMP_NS, 'map', 1.0, 2.0, 0.0, 0.0, 0.0, 0.1, 0.99),
        rclpy_read_pose_stamped, wire.decode_pose_stamped),
    'PoseArray[8] (points)': (
        rclpy_pose_array,
        lambda: wire.encode_point_array(STAMP_NS, 'map', POINTS),
        rclpy_read_pose_array, wire.decode_point_array),
    'PoseWithCovarianceStamped': (
        rclpy_pose_cov,
        lambda: wire.encode_pose_with_covariance_stamped(
            STAMP_NS, 'map', 1.0, 2.0, 0.0, 0.0, 0.0, 0.1, 0.99, COV),
        rclpy_read_pose_cov, wire.decode_pose_with_covariance_stamped),
}


def _us(fn, number: int, repeat: int) -> float:
    """Best-of-repeat microseconds per call."""
    return min(timeit.repeat(fn, number=number, repeat=repeat)) / number * 1e6


def main() -> None:
    """Time every case and print a table."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--number', type=int, default=20000)
    ap.add_argument('--repeat', type=int, default=5)
    args = ap.parse_args()
    print(f'{"message":28s} {"rclpy enc":>10s} {"ours enc":>9s} {"ratio":>6s} '
          f'{"rclpy dec":>10s} {"ours dec":>9s} {"ratio":>6s}   (us/msg, best of '
          f'{args.repeat} x {args.number})')
    for name, (r_enc, o_enc, r_dec, o_dec) in CASES.items():
        data = o_enc()
        rclpy_data = bytes(r_enc())
        assert len(data) == len(rclpy_data)
        t = [_us(r_enc, args.number, args.repeat), _us(o_enc, args.number, args.repeat),
             _us(lambda: r_dec(data), args.number, args.repeat),
             _us(lambda: o_dec(data), args.number, args.repeat)]
        print(f'{name:28s} {t[0]:10.2f} {t[1]:9.2f} {t[0] / t[1]:5.1f}x '
              f'{t[2]:10.2f} {t[3]:9.2f} {t[2] / t[3]:5.1f}x')
    stamp_us = _us(lambda: wire.decode_stamp(data), args.number, args.repeat)
    print(f'decode_stamp (any stamped message): {stamp_us:.2f} us')


if __name__ == '__main__':
    main()
