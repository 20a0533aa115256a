"""What each topic carries, as plain values, and its one encoding (pure: no rclpy).

Every topic of the graph table (``rover_common.graph``) has one :class:`TopicCodec` here:
``encode(stamp_ns, value) -> bytes`` (serialized CDR, published as is) and
``decode(data) -> (stamp_ns, value)``, which checks the frame id, finiteness, magnitudes
and unit quaternions, and raises :class:`BadMessage` (a ValueError) with the reason.
Sign conventions live here only (the torque sign of eq. 2, yaw as a quaternion about +z,
range/bearing as a base_link point). Nodes decode, step and encode with these; the
headless runner passes every value through ``decode(encode(...))`` of the same codec, so
graph and headless runner agree to the last bit by construction.
"""
from __future__ import annotations

import math
from typing import Any, Callable, Iterable, NamedTuple, Sequence

from rover_common import codec, wire
from rover_common.graph import BASE, MAP, TOPICS

__all__ = [
    'ABSURD', 'BadMessage', 'CODECS', 'Disturbance', 'GOAL_STATUSES', 'Odometry', 'Pose2D',
    'RoughTerrain',
    'SlamPose', 'Thrust', 'TopicCodec', 'TruthTwist', 'Velocity', 'codec_for', 'roundtrip',
]

ABSURD = 1e6  # any |value| above this in a pose/twist/force is rejected as absurd
MAX_SPEED = 100.0  # [m/s], [rad/s]: odometry above this is absurd for the rover (ours)
MAX_THRUST = 100.0  # [N], [N m]: a command above this is absurd for a 0.48 kg rover (ours)
MAX_RANGE_M = 1000.0  # a detection farther than this is absurd (ours)


class BadMessage(ValueError):
    """An incoming message that must be dropped (with a reason)."""


class Pose2D(NamedTuple):
    """A planar pose: position [m], yaw [rad] (REP-103: CCW positive, about +z)."""

    x_m: float
    y_m: float
    psi_rad: float


class TruthTwist(NamedTuple):
    """The true speed and yaw rate (eqs. 1-2 states)."""

    v_mps: float
    omega_radps: float


class Odometry(NamedTuple):
    """Track odometry: measured speed V and yaw rate omega (eq. 38 inputs)."""

    speed_mps: float
    yaw_rate_radps: float


class Disturbance(NamedTuple):
    """The observers' disturbance estimates (eqs. 29-31)."""

    z_t1_hat: float  # [m/s^2]
    z_r1_hat: float  # [rad/s^2]


class RoughTerrain(NamedTuple):
    """The detector's flag with the magnitude and threshold it compared [m/s^2]."""

    detected: bool
    magnitude_mps2: float
    threshold_mps2: float


class SlamPose(NamedTuple):
    """The EKF pose and its covariance (xx, xy, xpsi, yy, ypsi, psipsi)."""

    pose: Pose2D
    cov: tuple[float, float, float, float, float, float]


GOAL_STATUSES = ('driving', 'reached', 'relocalising', 'uncertain')  # Velocity.goal_status codes


class Velocity(NamedTuple):
    """The guidance velocity (v_x, v_y) of eqs. 23-24 [m/s]; exactly zero = hold.

    ``goal_status`` (issue 17) is the guidance's goal claim, an index into
    :data:`GOAL_STATUSES`: 0 driving, 1 reached (a certain claim), 2 re-localising (a detour to
    re-observe a landmark), 3 uncertain (holding at the goal by the estimate, the claim not
    certain). It travels in ``linear.z`` of the TwistStamped.
    """

    v_x_mps: float
    v_y_mps: float
    goal_status: int = 0

    @property
    def hold(self) -> bool:
        """The goal is reached: the controller holds (the one hold rule)."""
        return self.v_x_mps == 0.0 and self.v_y_mps == 0.0


class Thrust(NamedTuple):
    """The command (U_c, M_c) of eqs. 13, 19 [N], [N m]."""

    u_c_n: float
    m_c_nm: float


class TopicCodec(NamedTuple):
    """The one encoding of a topic's value."""

    encode: Callable[[int, Any], bytes]
    decode: Callable[[bytes], tuple[int, Any]]


def finite_values(label: str, values: Iterable[float], *, limit: float = ABSURD) -> None:
    """Raise BadMessage unless every value is finite and at most ``limit`` in magnitude."""
    for v in values:
        if not math.isfinite(v):
            raise BadMessage(f'{label} has a non-finite value ({v!r})')
        if abs(v) > limit:
            raise BadMessage(f'{label} has an absurd magnitude ({v!r} > {limit:g})')


def checked_yaw(qx: float, qy: float, qz: float, qw: float, label: str) -> float:
    """Yaw of a finite unit quaternion; raises BadMessage otherwise."""
    finite_values(label, (qx, qy, qz, qw))
    if abs(qx * qx + qy * qy + qz * qz + qw * qw - 1.0) > 1e-6:
        raise BadMessage(f'{label} orientation is not a unit quaternion')
    return codec.quaternion_to_yaw(qx, qy, qz, qw)


def codec_for(key: str) -> TopicCodec:
    """Return the codec of topic ``key``."""
    return CODECS[key]


def roundtrip(key: str, stamp_ns: int, value: Any) -> Any:
    """``value`` as a subscriber of topic ``key`` reads it back (the headless runner)."""
    c = CODECS[key]
    return c.decode(c.encode(stamp_ns, value))[1]


# -- the codecs, one per topic ------------------------------------------------------------
_IDENTITY = (0.0, 0.0, 0.0, 1.0)
_COV_INDEX = (0, 1, 5, 7, 11, 35)  # (xx, xy, xpsi, yy, ypsi, psipsi) in the row-major 6x6
_COV_MIRROR = ((6, 1), (30, 5), (31, 11))  # lower triangle = upper (x, y, rot_z block)


def _frame(label: str, frame_id: str, expected: str | None) -> None:
    if expected is not None and frame_id != expected:
        raise BadMessage(f"{label} has frame_id '{frame_id}', expected '{expected}'")


def _wire(label: str, decode: Callable[[bytes], Any], data: bytes) -> Any:
    try:
        return decode(data)
    except wire.WireError as exc:
        raise BadMessage(f'{label}: {exc}') from exc


def _pose_codec(key: str, label: str) -> TopicCodec:
    frame = TOPICS[key].frame_id
    assert frame is not None

    def encode(stamp_ns: int, v: Pose2D) -> bytes:
        return wire.encode_pose_stamped(stamp_ns, frame, v[0], v[1], 0.0,
                                        *codec.yaw_to_quaternion(v[2]))

    def decode(data: bytes) -> tuple[int, Pose2D]:
        m = _wire(label, wire.decode_pose_stamped, data)
        _frame(label, m.frame_id, frame)
        finite_values(label, (m.x, m.y))
        return m.stamp_ns, Pose2D(m.x, m.y, checked_yaw(m.qx, m.qy, m.qz, m.qw, label))
    return TopicCodec(encode, decode)


def _twist_codec(key: str, label: str, make: Callable[[float, float], Any], *,
                 angular: bool, limit: float = ABSURD) -> TopicCodec:
    """Return a TwistStamped codec: (linear.x, angular.z) or, ``angular=False``, (linear.x, .y)."""
    frame = TOPICS[key].frame_id
    assert frame is not None

    def encode(stamp_ns: int, v: Sequence[float]) -> bytes:
        if angular:
            return wire.encode_twist_stamped(stamp_ns, frame, v[0], 0.0, 0.0, 0.0, 0.0, v[1])
        return wire.encode_twist_stamped(stamp_ns, frame, v[0], v[1], 0.0, 0.0, 0.0, 0.0)

    def decode(data: bytes) -> tuple[int, Any]:
        m = _wire(label, wire.decode_twist_stamped, data)
        _frame(label, m.frame_id, frame)
        pair = (m.linear_x, m.angular_z) if angular else (m.linear_x, m.linear_y)
        finite_values(label, pair, limit=limit)
        return m.stamp_ns, make(*pair)
    return TopicCodec(encode, decode)


def _velocity_codec() -> TopicCodec:
    """Return the velocity codec: (v_x, v_y) in linear.x, .y, the goal status in linear.z."""
    frame = TOPICS['velocity'].frame_id
    assert frame is not None

    def encode(stamp_ns: int, v: Sequence[float]) -> bytes:
        status = float(v[2]) if len(v) > 2 else 0.0
        return wire.encode_twist_stamped(stamp_ns, frame, v[0], v[1], status, 0.0, 0.0, 0.0)

    def decode(data: bytes) -> tuple[int, Any]:
        m = _wire('velocity', wire.decode_twist_stamped, data)
        _frame('velocity', m.frame_id, frame)
        finite_values('velocity', (m.linear_x, m.linear_y))
        status = m.linear_z
        if status not in range(len(GOAL_STATUSES)):
            raise BadMessage(f'velocity: goal status linear.z must be one of '
                             f'0..{len(GOAL_STATUSES) - 1}, got {status!r}')
        return m.stamp_ns, Velocity(m.linear_x, m.linear_y, int(status))
    return TopicCodec(encode, decode)


def _points_codec(key: str, label: str) -> TopicCodec:
    """Planar points (x, y) [m] as a PoseArray (z = 0, identity orientation)."""
    frame = TOPICS[key].frame_id
    assert frame is not None

    def encode(stamp_ns: int, points: Sequence[tuple[float, float]]) -> bytes:
        return wire.encode_point_array(stamp_ns, frame, points)

    def decode(data: bytes) -> tuple[int, tuple[tuple[float, float], ...]]:
        m = _wire(label, wire.decode_point_array, data)
        _frame(label, m.frame_id, frame)
        for x, y in m.xy_points:
            finite_values(label, (x, y))
        return m.stamp_ns, m.xy_points
    return TopicCodec(encode, decode)


def _clock_encode(stamp_ns: int, _value: None = None) -> bytes:
    return wire.encode_clock(stamp_ns)


def _clock_decode(data: bytes) -> tuple[int, None]:
    return _wire('clock', wire.decode_clock, data).stamp_ns, None


def _detections_encode(stamp_ns: int, rb: Sequence[tuple[float, float]]) -> bytes:
    """(range, bearing) pairs (eqs. 39-40) as base_link points (r cos phi, r sin phi)."""
    return wire.encode_point_array(stamp_ns, BASE,
                                   [codec.range_bearing_to_point(r, b) for r, b in rb])


def _detections_decode(data: bytes) -> tuple[int, tuple[tuple[float, float], ...]]:
    m = _wire('detections', wire.decode_point_array, data)
    _frame('detections', m.frame_id, BASE)
    out = []
    for x, y in m.xy_points:
        finite_values('detection', (x, y), limit=MAX_RANGE_M)
        r, b = codec.point_to_range_bearing(x, y)
        if r <= 0.0:
            raise BadMessage('detection at zero range')
        out.append((r, b))
    return m.stamp_ns, tuple(out)


def _disturbance_encode(stamp_ns: int, v: Disturbance) -> bytes:
    return wire.encode_accel_stamped(stamp_ns, BASE, v[0], 0.0, 0.0, 0.0, 0.0, v[1])


def _disturbance_decode(data: bytes) -> tuple[int, Disturbance]:
    m = _wire('disturbance', wire.decode_accel_stamped, data)
    _frame('disturbance', m.frame_id, BASE)
    finite_values('disturbance', (m.linear_x, m.angular_z))
    return m.stamp_ns, Disturbance(m.linear_x, m.angular_z)


def _rough_encode(stamp_ns: int, v: RoughTerrain) -> bytes:
    return wire.encode_vector3_stamped(stamp_ns, BASE, 1.0 if v[0] else 0.0, v[1], v[2])


def _rough_decode(data: bytes) -> tuple[int, RoughTerrain]:
    m = _wire('rough_terrain', wire.decode_vector3_stamped, data)
    _frame('rough_terrain', m.frame_id, BASE)
    finite_values('rough_terrain', (m.x, m.y, m.z))
    if m.x not in (0.0, 1.0):
        raise BadMessage(f'rough_terrain.x must be 0 or 1, got {m.x!r}')
    return m.stamp_ns, RoughTerrain(m.x == 1.0, m.y, m.z)


def _slam_pose_encode(stamp_ns: int, v: SlamPose) -> bytes:
    c = [0.0] * 36  # row-major over (x, y, z, rot_x, rot_y, rot_z)
    for i, value in zip(_COV_INDEX, v[1]):
        c[i] = value
    for lower, upper in _COV_MIRROR:
        c[lower] = c[upper]
    x, y, psi = v[0]
    return wire.encode_pose_with_covariance_stamped(stamp_ns, MAP, x, y, 0.0,
                                                    *codec.yaw_to_quaternion(psi), c)


def _slam_pose_decode(data: bytes) -> tuple[int, SlamPose]:
    m = _wire('pose', wire.decode_pose_with_covariance_stamped, data)
    _frame('pose', m.frame_id, MAP)
    finite_values('pose', (m.x, m.y))
    cov = tuple(m.covariance[i] for i in _COV_INDEX)
    finite_values('pose covariance', cov, limit=math.inf)
    pose = Pose2D(m.x, m.y, checked_yaw(m.qx, m.qy, m.qz, m.qw, 'pose'))
    return m.stamp_ns, SlamPose(pose, cov)


def _thrust_encode(stamp_ns: int, v: Thrust) -> bytes:
    force_x, torque_z = codec.thrust_to_wrench(v[0], v[1])
    return wire.encode_wrench_stamped(stamp_ns, BASE, force_x, 0.0, 0.0, 0.0, 0.0, torque_z)


def _thrust_decode(data: bytes) -> tuple[int, Thrust]:
    m = _wire('thrust', wire.decode_wrench_stamped, data)
    _frame('thrust', m.frame_id, BASE)
    u_c, m_c = codec.wrench_to_thrust(m.force_x, m.torque_z)
    finite_values('thrust', (u_c, m_c), limit=MAX_THRUST)
    return m.stamp_ns, Thrust(u_c, m_c)


CODECS: dict[str, TopicCodec] = {
    'clock': TopicCodec(_clock_encode, _clock_decode),
    'ground_truth': _pose_codec('ground_truth', 'ground truth'),
    'ground_truth_twist': _twist_codec('ground_truth_twist', 'ground truth twist', TruthTwist,
                                       angular=True),
    'odometry': _twist_codec('odometry', 'odometry', Odometry, angular=True, limit=MAX_SPEED),
    'landmark_detections': TopicCodec(_detections_encode, _detections_decode),
    'disturbance': TopicCodec(_disturbance_encode, _disturbance_decode),
    'rough_terrain': TopicCodec(_rough_encode, _rough_decode),
    'slam_pose': TopicCodec(_slam_pose_encode, _slam_pose_decode),
    'slam_landmarks': _points_codec('slam_landmarks', 'landmarks'),
    'setpoint': _pose_codec('setpoint', 'setpoint'),
    'velocity': _velocity_codec(),
    'hazards': _points_codec('hazards', 'hazards'),
    'thrust': TopicCodec(_thrust_encode, _thrust_decode),
}
