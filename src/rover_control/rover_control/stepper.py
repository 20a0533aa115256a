"""One controller step, shared by the node and the headless runner (no rclpy).

:class:`ControllerStepper` holds the DI controller and the stamp of the last step; step k
maps the SLAM pose, the guidance's setpoint and velocity, the observer's disturbance and
the odometry, all stamped t_k, to the thrust command (U_c, M_c) of eqs. 13, 19. The hold
rule is ``Velocity.hold`` (exactly zero velocity: the goal is reached).
"""
from __future__ import annotations

import math
from typing import Any, Mapping

from rover_common.messages import Disturbance, Odometry, Pose2D, Thrust, Velocity
from rover_control.di import ControlError, ThrustCommand
from rover_control.settings import build_controller


class ControllerStepper:
    """The DI controller of the graph, step by step."""

    def __init__(self, values: Mapping[str, Any]) -> None:
        self.controller = build_controller(values)
        self.t_ns: int | None = None  # stamp of the last step
        self.command: ThrustCommand | None = None  # the last step's full command

    def step(self, t_ns: int, pose: Pose2D, setpoint: Pose2D, velocity: Velocity,
             disturbance: Disturbance, odometry: Odometry) -> Thrust:
        """Step k at stamp ``t_ns``; raises ControlError on bad input or a non-finite command."""
        if self.t_ns is not None and t_ns <= self.t_ns:
            raise ControlError(f'step stamp {t_ns} ns is not after the previous {self.t_ns} ns')
        cmd = self.controller.compute(
            x_m=pose.x_m, y_m=pose.y_m, psi_rad=pose.psi_rad, speed_mps=odometry.speed_mps,
            yaw_rate_radps=odometry.yaw_rate_radps, x_c_m=setpoint.x_m, y_c_m=setpoint.y_m,
            psi_c_rad=setpoint.psi_rad, z_t1_hat=disturbance.z_t1_hat,
            z_r1_hat=disturbance.z_r1_hat, hold=velocity.hold)
        if not (math.isfinite(cmd.u_c_n) and math.isfinite(cmd.m_c_nm)):
            raise ControlError(f'thrust command is not finite: ({cmd.u_c_n!r}, {cmd.m_c_nm!r})')
        self.t_ns, self.command = t_ns, cmd
        return Thrust(cmd.u_c_n, cmd.m_c_nm)

    def reconfigure(self, values: Mapping[str, Any]) -> None:
        """Apply live parameter changes (gains, thrust limit): the controller is rebuilt."""
        self.controller = build_controller(values)


def build_controller_stepper(values: Mapping[str, Any]) -> ControllerStepper:
    """Build the graph entry's ControllerStepper from resolved values (no scenario)."""
    return ControllerStepper(values)
