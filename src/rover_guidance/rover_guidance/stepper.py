"""One guidance step, shared by the node and the headless runner (no rclpy).

:class:`GuidanceStepper` holds the potential-field guidance (its remembered hazards) and
the stamp of the last step; step k maps the SLAM pose and map and the observer's outputs,
all stamped t_k, to the setpoint (eqs. 26-28), the velocity field (eqs. 23-24) and the
remembered hazard points.
"""
from __future__ import annotations

import dataclasses
import math
from typing import Any, Mapping, NamedTuple, Sequence

from rover_common.messages import Disturbance, Pose2D, RoughTerrain, SlamPose, Velocity
from rover_guidance.config import GuidanceError
from rover_guidance.goal_claim import GoalClaim
from rover_guidance.guidance import GuidanceCommand
from rover_guidance.settings import apply_scenario, build_guidance, claim_config, guidance_config


class GuidanceOutput(NamedTuple):
    """What step k publishes: setpoint (x_c, y_c, psi_c), velocity (v_x, v_y), hazards."""

    setpoint: Pose2D
    velocity: Velocity
    hazards: tuple[tuple[float, float], ...]


class GuidanceStepper:
    """The potential-field guidance of the graph, step by step (scenario applied)."""

    def __init__(self, values: Mapping[str, Any]) -> None:
        self.guidance = build_guidance(values)
        self.claim = GoalClaim(claim_config(values))  # the goal claim (goal_claim.py)
        self.t_ns: int | None = None  # stamp of the last step
        self.command: GuidanceCommand | None = None  # the last step's full command

    def step(self, t_ns: int, pose: Pose2D | SlamPose, landmarks: Sequence[tuple[float, float]],
             disturbance: Disturbance, rough_terrain: RoughTerrain) -> GuidanceOutput:
        """Step k at stamp ``t_ns``; raises GuidanceError on bad input or a non-finite command.

        ``pose`` is the SLAM pose with its covariance (the goal claim needs it); a bare
        Pose2D claims by the estimate alone.
        """
        if self.t_ns is not None and t_ns <= self.t_ns:
            raise GuidanceError(f'step stamp {t_ns} ns is not after the previous {self.t_ns} ns')
        cov = None
        if isinstance(pose, SlamPose):
            cov = (pose.cov[0], pose.cov[1], pose.cov[3])
            pose = pose.pose
        if not all(math.isfinite(v) for v in (*pose, *(cov or ()))):
            raise GuidanceError(f'guidance pose must be finite, got {pose!r}, cov {cov!r}')
        self._retarget(self.claim.update(pose.x_m, pose.y_m, cov, landmarks),
                       self.claim.stop_radius_m)
        cmd = self.guidance.step(x_m=pose.x_m, y_m=pose.y_m, psi_rad=pose.psi_rad,
                                 landmarks_xy=landmarks, z_t1_hat=disturbance.z_t1_hat,
                                 detected=rough_terrain.detected)
        if not all(math.isfinite(v) for v in cmd[:6]):
            raise GuidanceError(f'guidance output is not finite: {cmd[:6]!r}')
        self.t_ns, self.command = t_ns, cmd
        return GuidanceOutput(Pose2D(cmd.x_c_m, cmd.y_c_m, cmd.psi_c_rad),
                              Velocity(cmd.v_x_mps, cmd.v_y_mps, int(self.claim.status)),
                              tuple(self.guidance.hazard_points()))

    def _retarget(self, target: tuple[float, float], stop_radius_m: float) -> None:
        """Steer the potentials to ``target`` (the goal, or a re-localisation landmark).

        They hold within ``stop_radius_m`` of it (the claim's, <= goal_stop_radius_m).
        """
        cfg = self.guidance.config
        if (cfg.goal_x_m, cfg.goal_y_m, cfg.goal_stop_radius_m) != (*target, stop_radius_m):
            self.guidance.config = dataclasses.replace(cfg, goal_x_m=target[0],
                                                       goal_y_m=target[1],
                                                       goal_stop_radius_m=stop_radius_m)

    def reconfigure(self, values: Mapping[str, Any]) -> None:
        """Apply live parameter changes: a new configuration, the remembered hazards kept."""
        self.guidance.config = guidance_config(values)
        self.claim.config = claim_config(values)
        self._retarget(self.claim.target, self.claim.stop_radius_m)


def build_guidance_stepper(values: Mapping[str, Any]) -> GuidanceStepper:
    """Build the graph entry's GuidanceStepper from resolved values (scenario applied here)."""
    return GuidanceStepper(apply_scenario(values))
