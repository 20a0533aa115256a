"""EKF-SLAM node (eqs. 37-43), unknown data association (graph node ``ekf_slam``).

Subscribes  /rover/odometry            TwistStamped (base_link): V, omega
            /rover/landmark_detections PoseArray (base_link): points (r cos phi, r sin phi)
Publishes   /slam/pose                 PoseWithCovarianceStamped (map)
            /slam/landmarks            PoseArray (map): confirmed landmark positions

Step k (both inputs stamped t_k, matched exactly): :class:`rover_slam.stepper.SlamStepper`
predicts over [t_k-1, t_k] with step k-1's (and, midpoint discretisation, step k's)
odometry, updates with z(k); both outputs carry t_k. A step whose covariance is no longer
finite publishes nothing (warned). Values are decoded and encoded with
``rover_common.messages.CODECS``.
"""
from __future__ import annotations

import dataclasses
from typing import Any, Mapping

from rover_common.messages import CODECS
from rover_common.ros import RoverNode, run_node
from rover_slam.settings import apply_scenario
from rover_slam.stepper import build_slam_stepper


class SlamNode(RoverNode):
    """Decode, sync by stamp, step the EKF-SLAM, encode."""

    NODE = 'ekf_slam'
    LIVE: frozenset[str] = frozenset()  # the array limit too: the monitor uses its start value

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.stepper = build_slam_stepper(self.values)
        self.nonfinite_steps = 0
        self.advertise_outputs()
        self.match_inputs()
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        """Build a candidate stepper (raises on invalid values)."""
        build_slam_stepper(values)

    def apply_live(self, values: Mapping[str, Any]) -> None:
        """Pass accepted changes to the stepper (the filter has no live parameters)."""
        self.stepper.reconfigure(apply_scenario(values))

    def step(self, t_ns: int, group: Mapping[str, Any]) -> None:
        """Step k with its matched inputs; publish its outputs."""
        if self.stopped:
            return
        out = self.stepper.step(t_ns, group['odometry'], group['landmark_detections'])
        if not out.finite:
            self.nonfinite_steps += 1
            self.warn_limited('nonfinite', 'SLAM covariance became non-finite; not publishing')
            return
        self.publish('slam_pose', CODECS['slam_pose'].encode(t_ns, out.pose))
        self.publish('slam_landmarks', CODECS['slam_landmarks'].encode(t_ns, out.landmarks))

    def stats(self) -> dict[str, Any]:
        """Counters, with the synchroniser's and the non-finite steps."""
        return {**super().stats(), 'sync': dataclasses.asdict(self.sync.stats),
                'nonfinite_steps': self.nonfinite_steps,
                'truncated_scans': self.stepper.truncated_scans,
                'detections_truncated': self.stepper.detections_truncated}


def main(args: list[str] | None = None) -> int:
    """Run the node (``ros2 run rover_slam ekf_slam``)."""
    return run_node(SlamNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
