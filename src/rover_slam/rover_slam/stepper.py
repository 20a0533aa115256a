"""Per-step use of the EKF-SLAM core, shared by the node and the headless runner (no rclpy)."""
from __future__ import annotations

from typing import Sequence

from rover_slam.ekf_slam import EkfSlam, RangeBearing, UpdateReport


def slam_step(slam: EkfSlam, *, previous_odometry: tuple[float, float] | None, dt_s: float,
              observations: Sequence[tuple[float, float]]) -> UpdateReport:
    """Step k: predict with step k-1's odometry (eq. 38, start-of-interval), then update with z(k)."""
    if previous_odometry is not None:
        slam.predict(speed_mps=previous_odometry[0], yaw_rate_radps=previous_odometry[1], dt_s=dt_s)
    return slam.update([RangeBearing(range_m=r, bearing_rad=b) for r, b in observations])
