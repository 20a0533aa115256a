"""Per-step use of the EKF-SLAM core, shared by the node and the headless runner (no rclpy)."""
from __future__ import annotations

from typing import Sequence

from rover_slam.ekf_slam import EkfSlam, RangeBearing, UpdateReport


def slam_step(slam: EkfSlam, *, previous_odometry: tuple[float, float] | None, dt_s: float,
              observations: Sequence[tuple[float, float]],
              odometry: tuple[float, float] | None = None) -> UpdateReport:
    """Step k: predict over [t_k-1, t_k] (eq. 38), then update with z(k).

    ``previous_odometry`` is step k-1's (V, omega), ``odometry`` step k's (same stamp as z(k)).
    Eq. 38 as printed (``motion_discretization: euler``) uses only step k-1's; the midpoint
    discretisation (ours) uses the mean of both (``odometry=None``: held from step k-1).
    """
    if previous_odometry is not None:
        end = (None, None) if odometry is None else odometry
        slam.predict(speed_mps=previous_odometry[0], yaw_rate_radps=previous_odometry[1],
                     dt_s=dt_s, end_speed_mps=end[0], end_yaw_rate_radps=end[1])
    return slam.update([RangeBearing(range_m=r, bearing_rad=b) for r, b in observations])
