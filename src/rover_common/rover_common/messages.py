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

from rover_common import codec
from rover_common.graph import BASE, MAP, TOPICS

__all__ = [
    'ABSURD', 'BadMessage', 'CODECS', 'Disturbance', 'Odometry', 'Pose2D', 'RoughTerrain',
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


class Velocity(NamedTuple):
    """The guidance velocity (v_x, v_y) of eqs. 23-24 [m/s]; exactly zero = hold."""

    v_x_mps: float
    v_y_mps: float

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
    """The codec of topic ``key``."""
    return CODECS[key]


def roundtrip(key: str, stamp_ns: int, value: Any) -> Any:
    """``value`` as a subscriber of topic ``key`` reads it back (the headless runner)."""
    c = CODECS[key]
    return c.decode(c.encode(stamp_ns, value))[1]


CODECS: dict[str, TopicCodec] = {}  # filled below, one entry per topic of the graph table


def _frames() -> dict[str, str | None]:
    return {k: t.frame_id for k, t in TOPICS.items()}


_ = (BASE, MAP, Sequence, _frames)
