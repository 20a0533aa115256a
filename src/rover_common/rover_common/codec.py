"""Exact conversions between core values and message fields (no rclpy).

Nodes convert through these functions and the headless runner applies the same round
trips, so the graph and the headless runner see bit-identical numbers.
"""
from __future__ import annotations

import math


def yaw_to_quaternion(yaw_rad: float) -> tuple[float, float, float, float]:
    """Planar yaw -> quaternion (x, y, z, w) about +z (REP-103: CCW positive)."""
    half = 0.5 * yaw_rad
    return 0.0, 0.0, math.sin(half), math.cos(half)


def quaternion_to_yaw(x: float, y: float, z: float, w: float) -> float:
    """Quaternion -> yaw about +z in (-pi, pi] (general formula, valid for planar poses)."""
    yaw = math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))
    return math.pi if yaw == -math.pi else yaw


def yaw_through_quaternion(yaw_rad: float) -> float:
    """Return the yaw a subscriber reads back after the publisher encoded ``yaw_rad``."""
    return quaternion_to_yaw(*yaw_to_quaternion(yaw_rad))


def range_bearing_to_point(range_m: float, bearing_rad: float) -> tuple[float, float]:
    """Polar measurement (eqs. 39-40) -> point in base_link [m]."""
    return range_m * math.cos(bearing_rad), range_m * math.sin(bearing_rad)


def point_to_range_bearing(x_m: float, y_m: float) -> tuple[float, float]:
    """Point in base_link -> (range [m], bearing [rad])."""
    return math.hypot(x_m, y_m), math.atan2(y_m, x_m)


def range_bearing_through_point(range_m: float, bearing_rad: float) -> tuple[float, float]:
    """Return what the SLAM node reads back from the sensor's PoseArray."""
    return point_to_range_bearing(*range_bearing_to_point(range_m, bearing_rad))


def thrust_to_wrench(u_c_n: float, m_c_nm: float) -> tuple[float, float]:
    """(U_c, M_c) -> WrenchStamped (force.x [N], torque.z [N m], CCW positive).

    M_c = b (F1 - F2) turns toward negative yaw (eq. 2), so torque.z = -M_c.
    """
    return u_c_n, -m_c_nm


def wrench_to_thrust(force_x_n: float, torque_z_nm: float) -> tuple[float, float]:
    """WrenchStamped -> (U_c, M_c); exact inverse of ``thrust_to_wrench``."""
    return force_x_n, -torque_z_nm


def stamp_to_ns(sec: int, nanosec: int) -> int:
    """Return the stamp (sec, nanosec) as integer nanoseconds."""
    return int(sec) * 1_000_000_000 + int(nanosec)


def ns_to_stamp(t_ns: int) -> tuple[int, int]:
    """Return integer nanoseconds ``t_ns`` as a stamp (sec, nanosec)."""
    return t_ns // 1_000_000_000, t_ns % 1_000_000_000


def step_time_ns(step: int, dt_s: float) -> int:
    """Stamp of control step ``step``: an integer number of nanoseconds (no float drift)."""
    return step * round(dt_s * 1e9)
