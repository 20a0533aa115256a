"""rover_common.wire against the references: rclpy's serialize_message and rosbags.

rclpy (Fast-CDR) leaves alignment padding uninitialised, so against rclpy the bytes are
compared everywhere except at the padding positions, which this file derives on its own
from the layout rules (body offsets; align8 after the frame_id string; for PoseArray align4
before the count and align8 after it when there are poses). rosbags zeroes its padding, as
we do, so against rosbags the comparison is exact.
"""
from __future__ import annotations

import random
import struct

import pytest
from geometry_msgs import msg as gm
from rclpy.serialization import deserialize_message, serialize_message
from rosbags.typesys import Stores, get_typestore
from rosgraph_msgs.msg import Clock as RclClock

from rover_common import wire

NS = 1_000_000_000
FRAMES = ['', 'a', 'ab', 'abc', 'map', 'abcde', 'abcdef', 'abcdefg', 'abcdefgh',
          'base_link', 'câmera']
STAMPS = [0, 1, -1, NS - 1, NS, -NS - 1, 1_234_567_890_123_456_789,
          -(2**31) * NS, 2**31 * NS - 1]
ODD = [0.0, -0.0, 1.5, -2.25e-3, 1.7976931348623157e308, -1e308, 5e-324, 2.2250738585072e-308,
       float('nan'), float('inf'), float('-inf'), 123456.789]
TYPES = sorted(wire.CODECS)


def _values(n: int, seed: int) -> list[float]:
    """Return n doubles cycling through the awkward ones, deterministic per seed."""
    return [ODD[(seed + 5 * i) % len(ODD)] for i in range(n)]


def _same(a: float, b: float) -> bool:
    """Bit-identical doubles (nan == nan, -0.0 != 0.0)."""
    return struct.pack('<d', a) == struct.pack('<d', b)


def _align(offset: int, k: int) -> int:
    return offset + (-offset % k)


def _padding(data: bytes, typename: str) -> set[int]:
    """Absolute positions of alignment padding in a valid message, from the layout rules."""
    if typename == 'rosgraph_msgs/msg/Clock':
        return set()
    (length,) = struct.unpack_from('<I', data, 12)
    end = 12 + length                                         # body offset after frame_id
    if typename != 'geometry_msgs/msg/PoseArray':
        return {4 + i for i in range(end, _align(end, 8))}
    count_at = _align(end, 4)
    pads = {4 + i for i in range(end, count_at)}
    (n,) = struct.unpack_from('<I', data, 4 + count_at)
    if n:
        pads |= {4 + i for i in range(count_at + 4, _align(count_at + 4, 8))}
    return pads


def _assert_matches_rclpy(ours: bytes, theirs: bytes, typename: str) -> None:
    assert len(ours) == len(theirs)
    pads = _padding(ours, typename)
    for i, (a, b) in enumerate(zip(ours, theirs)):
        if i in pads:
            assert a == 0, f'our padding byte {i} is {a:#x}'
        else:
            assert a == b, f'byte {i}: ours {a:#04x}, rclpy {b:#04x}'


# ----------------------------------------------------------------------------- rclpy builders

def _stamp(msg_stamp, stamp_ns: int) -> None:
    msg_stamp.sec, msg_stamp.nanosec = divmod(stamp_ns, NS)


def _header(msg, stamp_ns: int, frame_id: str):
    _stamp(msg.header.stamp, stamp_ns)
    msg.header.frame_id = frame_id
    return msg


def _pose(p, v) -> None:
    p.position.x, p.position.y, p.position.z = v[0], v[1], v[2]
    p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = v[3:7]


def _two_vectors(a, b, v) -> None:
    a.x, a.y, a.z = v[0:3]
    b.x, b.y, b.z = v[3:6]


def _rclpy_message(typename: str, args: tuple):
    """Build the rclpy message for the wire encoder's positional arguments."""
    if typename == 'rosgraph_msgs/msg/Clock':
        m = RclClock()
        _stamp(m.clock, args[0])
        return m
    stamp_ns, frame_id, rest = args[0], args[1], args[2:]
    if typename == 'geometry_msgs/msg/PoseStamped':
        m = _header(gm.PoseStamped(), stamp_ns, frame_id)
        _pose(m.pose, rest)
    elif typename == 'geometry_msgs/msg/TwistStamped':
        m = _header(gm.TwistStamped(), stamp_ns, frame_id)
        _two_vectors(m.twist.linear, m.twist.angular, rest)
    elif typename == 'geometry_msgs/msg/WrenchStamped':
        m = _header(gm.WrenchStamped(), stamp_ns, frame_id)
        _two_vectors(m.wrench.force, m.wrench.torque, rest)
    elif typename == 'geometry_msgs/msg/AccelStamped':
        m = _header(gm.AccelStamped(), stamp_ns, frame_id)
        _two_vectors(m.accel.linear, m.accel.angular, rest)
    elif typename == 'geometry_msgs/msg/Vector3Stamped':
        m = _header(gm.Vector3Stamped(), stamp_ns, frame_id)
        m.vector.x, m.vector.y, m.vector.z = rest
    elif typename == 'geometry_msgs/msg/PoseArray':
        m = _header(gm.PoseArray(), stamp_ns, frame_id)
        for v in rest[0]:
            p = gm.Pose()
            _pose(p, v)
            m.poses.append(p)
    elif typename == 'geometry_msgs/msg/PoseWithCovarianceStamped':
        m = _header(gm.PoseWithCovarianceStamped(), stamp_ns, frame_id)
        _pose(m.pose.pose, rest[:7])
        m.pose.covariance = list(rest[7])
    else:
        raise AssertionError(typename)
    return m


def _fields_from_rclpy(typename: str, m) -> tuple:
    """Read the rclpy message back into the wire value's field order (independently)."""
    if typename == 'rosgraph_msgs/msg/Clock':
        return (m.clock.sec * NS + m.clock.nanosec,)
    head = (m.header.stamp.sec * NS + m.header.stamp.nanosec, m.header.frame_id)

    def pose(p):
        return (p.position.x, p.position.y, p.position.z, p.orientation.x, p.orientation.y,
                p.orientation.z, p.orientation.w)

    def vec(*vs):
        return tuple(c for v in vs for c in (v.x, v.y, v.z))

    if typename == 'geometry_msgs/msg/PoseStamped':
        return head + pose(m.pose)
    if typename == 'geometry_msgs/msg/TwistStamped':
        return head + vec(m.twist.linear, m.twist.angular)
    if typename == 'geometry_msgs/msg/WrenchStamped':
        return head + vec(m.wrench.force, m.wrench.torque)
    if typename == 'geometry_msgs/msg/AccelStamped':
        return head + vec(m.accel.linear, m.accel.angular)
    if typename == 'geometry_msgs/msg/Vector3Stamped':
        return head + vec(m.vector)
    if typename == 'geometry_msgs/msg/PoseArray':
        return head + (tuple(pose(p) for p in m.poses),)
    if typename == 'geometry_msgs/msg/PoseWithCovarianceStamped':
        return head + pose(m.pose.pose) + (tuple(float(c) for c in m.pose.covariance),)
    raise AssertionError(typename)


def _args(typename: str, stamp_ns: int, frame_id: str, seed: int, n_poses: int = 2) -> tuple:
    """Return the encoder arguments for one case."""
    if typename == 'rosgraph_msgs/msg/Clock':
        return (stamp_ns,)
    if typename == 'geometry_msgs/msg/PoseArray':
        v = _values(7 * n_poses, seed)
        return (stamp_ns, frame_id, [tuple(v[7 * i:7 * i + 7]) for i in range(n_poses)])
    if typename == 'geometry_msgs/msg/PoseWithCovarianceStamped':
        v = _values(43, seed)
        return (stamp_ns, frame_id, *v[:7], tuple(v[7:]))
    n = {'geometry_msgs/msg/PoseStamped': 7, 'geometry_msgs/msg/Vector3Stamped': 3}.get(
        typename, 6)
    return (stamp_ns, frame_id, *_values(n, seed))


def _flatten(value) -> list:
    out = []
    for f in value:
        if isinstance(f, tuple):
            out.extend(_flatten(f))
        else:
            out.append(f)
    return out


def _assert_same_fields(got: tuple, want: tuple) -> None:
    g, w = _flatten(got), _flatten(want)
    assert len(g) == len(w)
    for a, b in zip(g, w):
        if isinstance(b, float):
            assert isinstance(a, float) and _same(a, b), (a, b)
        else:
            assert a == b and type(a) is type(b), (a, b)


def _rclpy_class(typename: str):
    return RclClock if typename.endswith('/Clock') else getattr(gm, typename.split('/')[-1])


# ----------------------------------------------------------------------------- round trips

CASES = [(t, s, f, k) for t in TYPES for k, (s, f) in enumerate(
    [(STAMPS[i % len(STAMPS)], FRAMES[i % len(FRAMES)]) for i in range(len(FRAMES))])]


@pytest.mark.parametrize(('typename', 'stamp_ns', 'frame_id', 'seed'), CASES)
def test_encode_matches_rclpy_and_decode_reads_rclpy(typename, stamp_ns, frame_id, seed):
    """Ours == rclpy's bytes off padding; decoding rclpy's bytes gives its fields."""
    encode, decode = wire.CODECS[typename]
    args = _args(typename, stamp_ns, frame_id, seed)
    msg = _rclpy_message(typename, args)
    theirs = bytes(serialize_message(msg))
    ours = encode(*args)
    _assert_matches_rclpy(ours, theirs, typename)
    value = decode(theirs)                       # rclpy's bytes, with its garbage padding
    _assert_same_fields(value, _fields_from_rclpy(typename, msg))
    _assert_same_fields(value, _fields_from_rclpy(typename,
                                                  deserialize_message(ours,
                                                                      _rclpy_class(typename))))
    assert encode(*value) == ours
    _assert_same_fields(decode(memoryview(ours)), value)
    _assert_same_fields(decode(bytearray(ours)), value)
    assert wire.decode_stamp(theirs) == stamp_ns


@pytest.mark.parametrize('n_poses', [0, 1, 2, 7])
@pytest.mark.parametrize('frame_id', FRAMES)
def test_pose_array_sizes(n_poses, frame_id):
    """PoseArray of 0, 1, 2, 7 poses over every string alignment."""
    typename = 'geometry_msgs/msg/PoseArray'
    args = _args(typename, 42 * NS + 7, frame_id, n_poses, n_poses)
    msg = _rclpy_message(typename, args)
    theirs = bytes(serialize_message(msg))
    ours = wire.encode_pose_array(*args)
    _assert_matches_rclpy(ours, theirs, typename)
    value = wire.decode_pose_array(theirs)
    assert len(value.poses) == n_poses
    assert all(isinstance(p, wire.Pose) for p in value.poses)
    _assert_same_fields(value, _fields_from_rclpy(typename, msg))


@pytest.mark.parametrize('n_points', [0, 1, 2, 7, 40])
@pytest.mark.parametrize('frame_id', ['', 'ab', 'map', 'base_link'])
def test_point_array_is_planar_pose_array(n_points, frame_id):
    """The planar fast path is a PoseArray with z = 0 and identity orientation."""
    pts = [(0.5 * i - 3.0, -1.25 * i) for i in range(n_points)]
    ours = wire.encode_point_array(7, frame_id, pts)
    assert ours == wire.encode_pose_array(7, frame_id,
                                          [(x, y, 0.0, 0.0, 0.0, 0.0, 1.0) for x, y in pts])
    back = wire.decode_point_array(ours)
    assert back == (7, frame_id, tuple(pts))
    m = deserialize_message(ours, gm.PoseArray)
    assert [(p.position.x, p.position.y, p.position.z, p.orientation.w)
            for p in m.poses] == [(x, y, 0.0, 1.0) for x, y in pts]


def test_layout_by_hand():
    """PoseArray 'ab', one pose: count pads to 4, first double pads to 8 (body offsets)."""
    data = wire.encode_point_array(NS + 5, 'ab', [(1.0, 2.0)])
    assert data[:4] == b'\x00\x01\x00\x00'
    assert struct.unpack_from('<iII', data, 4) == (1, 5, 3)
    assert data[16:20] == b'ab\x00\x00'                   # string ends at body 15, pad 1
    assert struct.unpack_from('<I', data, 20) == (1,)      # count at body 16
    assert data[24:28] == b'\x00' * 4                      # pad to body 24
    assert struct.unpack_from('<7d', data, 28) == (1.0, 2.0, 0.0, 0.0, 0.0, 0.0, 1.0)
    assert len(data) == 28 + 56
    assert wire.encode_clock(-1) == b'\x00\x01\x00\x00' + struct.pack('<iI', -1, NS - 1)


# ----------------------------------------------------------------------------- rosbags

@pytest.fixture(scope='module')
def typestore():
    """Return the rosbags Jazzy type store."""
    return get_typestore(Stores.ROS2_JAZZY)


def _rosbags_message(ts, typename: str, args: tuple):
    T = ts.types
    Time, Header = T['builtin_interfaces/msg/Time'], T['std_msgs/msg/Header']
    V3, Pt, Q = (T['geometry_msgs/msg/Vector3'], T['geometry_msgs/msg/Point'],
                 T['geometry_msgs/msg/Quaternion'])

    def time(ns):
        sec, nanosec = divmod(ns, NS)
        return Time(sec=sec, nanosec=nanosec)

    def pose(v):
        return T['geometry_msgs/msg/Pose'](position=Pt(x=v[0], y=v[1], z=v[2]),
                                           orientation=Q(x=v[3], y=v[4], z=v[5], w=v[6]))

    if typename == 'rosgraph_msgs/msg/Clock':
        return T[typename](clock=time(args[0]))
    import numpy as np
    head = Header(stamp=time(args[0]), frame_id=args[1])
    r = args[2:]
    short = typename.split('/')[-1]
    if short == 'PoseStamped':
        return T[typename](header=head, pose=pose(r))
    if short in ('TwistStamped', 'AccelStamped', 'WrenchStamped'):
        inner = short[:-len('Stamped')]
        a, b = V3(x=r[0], y=r[1], z=r[2]), V3(x=r[3], y=r[4], z=r[5])
        names = ('force', 'torque') if inner == 'Wrench' else ('linear', 'angular')
        body = T[f'geometry_msgs/msg/{inner}'](**dict(zip(names, (a, b))))
        return T[typename](header=head, **{inner.lower(): body})
    if short == 'Vector3Stamped':
        return T[typename](header=head, vector=V3(x=r[0], y=r[1], z=r[2]))
    if short == 'PoseArray':
        return T[typename](header=head, poses=[pose(v) for v in r[0]])
    pwc = T['geometry_msgs/msg/PoseWithCovariance'](
        pose=pose(r[:7]), covariance=np.array(r[7], dtype=np.float64))
    return T[typename](header=head, pose=pwc)


@pytest.mark.parametrize('typename', TYPES)
@pytest.mark.parametrize('frame_id', ['', 'abc', 'map', 'abcdef', 'base_link'])
def test_encode_equals_rosbags_exactly(typestore, typename, frame_id):
    """Rosbags zeroes padding as we do, so the bytes are identical."""
    args = _args(typename, 1_700_000_000 * NS + 123, frame_id, 3)
    theirs = bytes(typestore.serialize_cdr(_rosbags_message(typestore, typename, args),
                                           typename))
    assert wire.CODECS[typename][0](*args) == theirs


# ----------------------------------------------------------------------------- errors

DECODERS = [wire.decode_stamp, wire.decode_clock, wire.decode_pose_stamped,
            wire.decode_twist_stamped, wire.decode_wrench_stamped, wire.decode_accel_stamped,
            wire.decode_vector3_stamped, wire.decode_pose_array, wire.decode_point_array,
            wire.decode_pose_with_covariance_stamped]


def _valid_samples() -> list[tuple[str, bytes]]:
    out = []
    for k, typename in enumerate(TYPES):
        for frame_id in ('', 'map', 'base_link', 'abcdefg'):
            out.append((typename,
                        wire.CODECS[typename][0](*_args(typename, 5 * NS + k, frame_id, k))))
    return out


def _decode_all(data) -> None:
    for decode in DECODERS:
        try:
            decode(data)
        except wire.WireError:
            pass


def test_fuzz_decoders_raise_only_wire_error():
    """Random bytes, truncations, bit flips, trailing junk: only WireError."""
    rng = random.Random(20261214)
    samples = _valid_samples()
    for _ in range(1500):
        _decode_all(rng.randbytes(rng.randrange(0, 120)))
        _decode_all(b'\x00\x01\x00\x00' + rng.randbytes(rng.randrange(0, 120)))
    for _, data in samples:
        for cut in range(len(data)):
            _decode_all(data[:cut])
            _decode_all(memoryview(data)[:cut])
        for _ in range(60):
            flipped = bytearray(data)
            for _ in range(rng.randrange(1, 4)):
                flipped[rng.randrange(len(data))] ^= 1 << rng.randrange(8)
            _decode_all(bytes(flipped))
        _decode_all(data + rng.randbytes(rng.randrange(1, 9)))


def test_every_truncation_and_extension_of_a_valid_message_is_rejected():
    """No prefix of a message decodes, nor the message plus 1..8 bytes."""
    for typename, data in _valid_samples():
        decode = wire.CODECS[typename][1]
        decode(data)
        for cut in range(len(data)):
            with pytest.raises(wire.WireError):
                decode(data[:cut])
        for extra in range(1, 9):
            with pytest.raises(wire.WireError, match='trailing bytes'):
                decode(data + bytes(extra))


def test_padding_content_is_ignored():
    """Padding bytes may hold garbage (rclpy leaves them uninitialised)."""
    for typename, data in _valid_samples():
        dirty = bytearray(data)
        for i in _padding(data, typename):
            dirty[i] = 0xA5
        decode = wire.CODECS[typename][1]
        _assert_same_fields(decode(bytes(dirty)), decode(data))


def test_error_messages_are_clear():
    """Each malformation names what is wrong."""
    good = wire.encode_pose_stamped(0, 'map', 0, 0, 0, 0, 0, 0, 1)
    with pytest.raises(wire.WireError, match=r'00 00 \(CDR_BE\) is not supported'):
        wire.decode_pose_stamped(b'\x00\x00' + good[2:])
    with pytest.raises(wire.WireError, match='too short for a Header: 3 bytes'):
        wire.decode_pose_stamped(good[:3])
    with pytest.raises(wire.WireError, match='PoseStamped truncated'):
        wire.decode_pose_stamped(good[:-1])
    with pytest.raises(wire.WireError, match='4 trailing bytes'):
        wire.decode_pose_stamped(good + b'\x00' * 4)
    with pytest.raises(wire.WireError, match='not NUL-terminated'):
        wire.decode_pose_stamped(good[:19] + b'x' + good[20:])
    with pytest.raises(wire.WireError, match='frame_id length 1000 exceeds'):
        wire.decode_pose_stamped(good[:12] + struct.pack('<I', 1000) + good[16:])
    with pytest.raises(wire.WireError, match='length 0'):
        wire.decode_pose_stamped(good[:12] + struct.pack('<I', 0) + good[16:])
    with pytest.raises(wire.WireError, match='not UTF-8'):
        wire.decode_pose_stamped(good[:16] + b'\xff\xfe\x00\x00' + good[20:])
    bad_ns = good[:8] + struct.pack('<I', NS) + good[12:]
    with pytest.raises(wire.WireError, match=r'nanosec 1000000000 is out of range'):
        wire.decode_stamp(bad_ns)
    with pytest.raises(wire.WireError, match=r'nanosec 1000000000 is out of range'):
        wire.decode_pose_stamped(bad_ns)
    arr = wire.encode_point_array(0, 'map', [])
    with pytest.raises(wire.WireError, match='count 5 does not fit'):
        wire.decode_pose_array(arr[:-4] + struct.pack('<I', 5))
    with pytest.raises(wire.WireError, match='count 4294967295 does not fit'):
        wire.decode_point_array(arr[:-4] + struct.pack('<I', 2**32 - 1) + bytes(64))


def test_encoders_reject_bad_values_with_wire_error():
    """Unencodable values raise WireError, not struct.error."""
    with pytest.raises(wire.WireError, match='outside the int32-seconds range'):
        wire.encode_clock(2**31 * NS)
    with pytest.raises(wire.WireError, match='outside the int32-seconds range'):
        wire.encode_clock(-(2**31) * NS - 1)
    with pytest.raises(wire.WireError, match='must be int nanoseconds'):
        wire.encode_clock(1.5)
    with pytest.raises(wire.WireError, match='contains NUL'):
        wire.encode_vector3_stamped(0, 'a\x00b', 0, 0, 0)
    with pytest.raises(wire.WireError, match='cannot encode PoseStamped'):
        wire.encode_pose_stamped(0, 'map', 'x', 0, 0, 0, 0, 0, 1)
    with pytest.raises(wire.WireError, match='covariance has 35 entries'):
        wire.encode_pose_with_covariance_stamped(0, 'map', 0, 0, 0, 0, 0, 0, 1, [0.0] * 35)
    with pytest.raises(wire.WireError, match='pose 1 has 2 entries'):
        wire.encode_pose_array(0, 'map', [(0.0,) * 7, (1.0, 2.0)])
    with pytest.raises(wire.WireError, match=r'\(x, y\) pairs'):
        wire.encode_point_array(0, 'map', [(1.0, 2.0, 3.0)])
    import numpy as np
    assert wire.encode_clock(np.int64(NS + 1)) == wire.encode_clock(NS + 1)


def test_no_ros_imports():
    """The codec imports no ROS package (nor numpy)."""
    import subprocess
    import sys
    code = ('import sys, rover_common.wire\n'
            "print(sorted(m for m in sys.modules if m.split('.')[0] in "
            "('rclpy', 'rosidl_runtime_py', 'geometry_msgs', 'std_msgs', 'rosbags', 'numpy')))")
    out = subprocess.run([sys.executable, '-c', code], capture_output=True, text=True,
                         timeout=60)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == '[]'
