"""One EKF-SLAM step, shared by the node, the headless runner and the marker node (no rclpy).

:class:`SlamStepper` holds all per-step state: the filter and step k-1's (stamp, odometry).
Step k (odometry and detections stamped t_k): predict over [t_k-1, t_k] with
T = (t_k - t_k-1) / 1e9 from the integer-ns stamps (eq. 38), update with z(k) (eqs. 39-40).
"""
from __future__ import annotations

import math
from typing import Any, Mapping, NamedTuple, Sequence

from rover_common.messages import Odometry, Pose2D, SlamPose
from rover_slam.filter import EkfSlam, EkfSlamError, RangeBearing, UpdateReport
from rover_slam.settings import apply_scenario, build_slam, slam_config


class SlamOutput(NamedTuple):
    """What step k publishes: the pose with its covariance and the confirmed map.

    ``finite`` is False when the filter's pose or covariance is no longer finite (a diverged
    filter): the node then publishes nothing for the step.
    """

    pose: SlamPose
    landmarks: tuple[tuple[float, float], ...]
    finite: bool


def slam_step(slam: EkfSlam, *, previous_odometry: tuple[float, float] | None, dt_s: float,
              observations: Sequence[tuple[float, float]],
              odometry: tuple[float, float] | None = None) -> UpdateReport:
    """Step k on a bare filter: predict over [t_k-1, t_k] (eq. 38), then update with z(k).

    ``previous_odometry`` is step k-1's (V, omega), ``odometry`` step k's (same stamp as z(k)).
    Eq. 38 as printed (``motion_discretization: euler``) uses only step k-1's; the midpoint
    discretisation (ours) uses the mean of both (``odometry=None``: held from step k-1).
    """
    if previous_odometry is not None:
        end = (None, None) if odometry is None else odometry
        slam.predict(speed_mps=previous_odometry[0], yaw_rate_radps=previous_odometry[1],
                     dt_s=dt_s, end_speed_mps=end[0], end_yaw_rate_radps=end[1])
    return slam.update([RangeBearing(range_m=r, bearing_rad=b) for r, b in observations])


class SlamStepper:
    """The EKF-SLAM of the graph, step by step (values resolved, scenario applied)."""

    def __init__(self, values: Mapping[str, Any]) -> None:
        self.slam = build_slam(values)
        self.previous: tuple[int, Odometry] | None = None  # step k-1's (stamp [ns], odometry)
        self.report: UpdateReport | None = None  # the last update's outcome
        self.max_detections = int(values['max_detections_per_scan'])  # 0: all
        self.truncated_scans = 0  # scans with more detections than that ...
        self.detections_truncated = 0  # ... and the far ones left out

    def step(self, t_ns: int, odometry: Odometry,
             observations: Sequence[tuple[float, float]]) -> SlamOutput:
        """Step k at stamp ``t_ns``: step k's odometry and its (range_m, bearing_rad) list."""
        previous, dt_s = None, 1.0
        if self.previous is not None:
            t_prev, previous = self.previous
            if t_ns <= t_prev:
                raise EkfSlamError(f'step stamp {t_ns} ns is not after the previous {t_prev} ns')
            dt_s = (t_ns - t_prev) / 1e9
        self.report = slam_step(self.slam, previous_odometry=previous, dt_s=dt_s,
                                observations=self.nearest(observations), odometry=odometry)
        self.previous = (t_ns, odometry)
        return self.output()

    def nearest(self, observations: Sequence[tuple[float, float]]
                ) -> Sequence[tuple[float, float]]:
        """Return the ``max_detections_per_scan`` nearest detections, in their order.

        More than that in view (a dense world) is not bad input: the nearest are used (ties
        by order) and the rest counted (``truncated_scans``, ``detections_truncated``), the
        same in the node and the headless runner.
        """
        n = self.max_detections
        if n == 0 or len(observations) <= n:
            return observations
        keep = sorted(sorted(range(len(observations)), key=lambda i: (observations[i][0], i))[:n])
        self.truncated_scans += 1
        self.detections_truncated += len(observations) - n
        return [observations[i] for i in keep]

    def output(self) -> SlamOutput:
        """Return the current estimate as step outputs."""
        x, c = self.slam.pose, self.slam.pose_cov
        cov = (float(c[0, 0]), float(c[0, 1]), float(c[0, 2]), float(c[1, 1]), float(c[1, 2]),
               float(c[2, 2]))
        pose = Pose2D(float(x[0]), float(x[1]), float(x[2]))
        landmarks = tuple((float(a), float(b)) for a, b in self.slam.landmarks)
        finite = all(math.isfinite(v) for v in (*pose, *cov))
        return SlamOutput(SlamPose(pose, cov), landmarks, finite)

    def reconfigure(self, values: Mapping[str, Any]) -> None:
        """Apply parameter changes.

        The filter has no live parameters: a change of its configuration after the first
        step raises EkfSlamError (before it, the filter is rebuilt).
        """
        config = slam_config(values)
        if config == self.slam.config:
            return
        if self.previous is not None:
            raise EkfSlamError('the EKF-SLAM configuration cannot change after the first step')
        self.slam = EkfSlam(config=config)


def build_slam_stepper(values: Mapping[str, Any]) -> SlamStepper:
    """Build the graph entry's SlamStepper from resolved values (scenario applied here)."""
    return SlamStepper(apply_scenario(values))
