"""Wrapping angles to (-pi, pi] (pure: no rclpy).

:func:`wrap_angle` is the one wrap of the workspace (simulator, sensor, controller).

The EKF-SLAM wraps with :func:`wrap_angle_slam` (and :func:`wrap_angles_slam` on arrays):
the same interval, another formula, ``pi - ((pi - a) mod 2 pi)``. The two differ in the
last bit for about a fifth of the angles already inside (-pi, pi] (each rounds in its
first addition, at a different place), and the trajectories are reproduced bit for bit, so
the SLAM keeps its formula. Measured on the paper scenario, using either formula
everywhere moves the trajectory by at most 1e-14 (m, rad) and changes no outcome.
"""
from __future__ import annotations

import math

import numpy as np
from numpy.typing import NDArray

__all__ = ['wrap_angle', 'wrap_angle_slam', 'wrap_angles_slam']

_TWO_PI = 2.0 * math.pi


def wrap_angle(angle_rad: float) -> float:
    """Wrap an angle to (-pi, pi]: ``fmod(a + pi, 2 pi) - pi``, shifted into the interval."""
    a = math.fmod(angle_rad + math.pi, _TWO_PI)
    if a <= 0.0:
        a += _TWO_PI
    return a - math.pi


def wrap_angle_slam(angle_rad: float) -> float:
    """Wrap an angle to (-pi, pi] as the EKF-SLAM does: ``pi - ((pi - a) mod 2 pi)``."""
    wrapped = math.pi - (math.pi - angle_rad) % _TWO_PI
    if wrapped <= -math.pi:  # (pi - a) % 2pi may round up to exactly 2pi
        wrapped += _TWO_PI
    return wrapped


def wrap_angles_slam(angles_rad: NDArray[np.float64]) -> NDArray[np.float64]:
    """Vectorised :func:`wrap_angle_slam`: element-wise to (-pi, pi]."""
    wrapped = math.pi - np.mod(math.pi - angles_rad, _TWO_PI)
    result: NDArray[np.float64] = np.where(wrapped <= -math.pi, wrapped + _TWO_PI, wrapped)
    return result
