"""Potential-field guidance, paper eqs. (21)-(28) with the moving repulsive potential (32)-(36).

Pure core: no rclpy. :class:`PotentialGuidance` sums, per step, the steering and obstacle
fields (``rover_guidance.fields``), the remembered hazards' field
(``rover_guidance.hazards``) and the goal capture (``rover_guidance.goal_capture``) into the
position/heading command. The design is in docs/design.md.
"""
from __future__ import annotations

import math
from typing import NamedTuple, Sequence

from rover_guidance.config import GuidanceConfig, GuidanceError, LookaheadNorm
from rover_guidance.fields import (heading_command, lookahead_factor, lookahead_offset,
                                   repulsive_gradient, speed_command, steering_gradient)
from rover_guidance.goal_capture import goal_capture, line_of_sight_weight
from rover_guidance.hazards import HazardMemory


class GuidanceCommand(NamedTuple):
    """One guidance output: setpoint (eqs. 26-28), speed and velocity (eqs. 23-25), flags."""

    x_c_m: float        # eq. (27)
    y_c_m: float        # eq. (28)
    psi_c_rad: float    # eq. (26)
    v_c_mps: float      # eq. (25)
    v_x_mps: float      # eq. (23)
    v_y_mps: float      # eq. (24)
    goal_reached: bool
    hazard_count: int


class PotentialGuidance(HazardMemory):
    """Steering + obstacle + moving repulsive potentials -> position/heading command.

    The hazard memory (:class:`HazardMemory`) is its base: its remembered hazards are the
    guidance's state.
    """

    def __init__(self, *, config: GuidanceConfig) -> None:
        super().__init__(config=config)
        self.goal_reached = False

    # -- eqs. (23)-(28) ------------------------------------------------------------------
    def step(self, *, x_m: float, y_m: float, psi_rad: float,
             landmarks_xy: Sequence[tuple[float, float]], z_t1_hat: float,
             detected: bool) -> GuidanceCommand:
        """One guidance step from the estimated pose, mapped landmarks and the observer."""
        vals = (x_m, y_m, psi_rad, z_t1_hat)
        if not all(math.isfinite(v) for v in vals):
            raise GuidanceError(f'guidance inputs must be finite, got {vals!r}')
        for lx, ly in landmarks_xy:
            if not (math.isfinite(lx) and math.isfinite(ly)):
                raise GuidanceError('landmark coordinates must be finite')
        cfg = self.config
        self.update_hazards(x_m, y_m, psi_rad, z_t1_hat, detected)
        dist = math.hypot(x_m - cfg.goal_x_m, y_m - cfg.goal_y_m)
        if dist <= cfg.goal_stop_radius_m:
            self.goal_reached = True
        gx, gy = steering_gradient(x_m, y_m, cfg.goal_x_m, cfg.goal_y_m, c_s=cfg.c_s, l_s=cfg.l_s)
        v_x, v_y = -gx, -gy
        for lx, ly in landmarks_xy:
            ox, oy = repulsive_gradient(x_m, y_m, lx, ly, c_r=cfg.obstacle_c_r,
                                        l_r=cfg.obstacle_l_r)
            v_x -= ox
            v_y -= oy
        hx, hy = self.hazard_field(x_m, y_m, detected)
        if cfg.goal_capture_radius_m > 0.0 and dist < 2.0 * cfg.goal_capture_radius_m:
            sight = line_of_sight_weight(x_m, y_m, cfg.goal_x_m, cfg.goal_y_m,
                                         self.hazard_points(),
                                         goal_scale_m=cfg.capture_goal_scale_m)
            hx, hy = goal_capture(hx, hy, cfg.goal_x_m - x_m, cfg.goal_y_m - y_m,
                                  math.hypot(gx, gy), radius_m=cfg.goal_capture_radius_m,
                                  weight=sight)
        v_x += hx
        v_y += hy
        speed = math.hypot(v_x, v_y)
        if cfg.max_speed_mps > 0.0 and speed > cfg.max_speed_mps:
            v_x, v_y = v_x * cfg.max_speed_mps / speed, v_y * cfg.max_speed_mps / speed
        if self.goal_reached:
            return GuidanceCommand(x_m, y_m, psi_rad, 0.0, 0.0, 0.0, True, len(self.hazards))
        if cfg.lookahead_norm is LookaheadNorm.EUCLIDEAN:
            fx = fy = lookahead_factor(dist)
        else:
            fx = lookahead_factor(abs(x_m - cfg.goal_x_m))
            fy = lookahead_factor(abs(y_m - cfg.goal_y_m))
        ox, oy = lookahead_offset(v_x, v_y, fx, fy, floor_mps=cfg.approach_speed_floor_mps)
        psi_c = heading_command(v_x, v_y)
        if (cfg.reverse_while_detected and detected
                and abs(math.remainder(psi_c - psi_rad, 2.0 * math.pi)) > 0.5 * math.pi):
            # A crawler can back up: keep the rear toward the field direction, so the
            # position command (27)-(28) lies behind and the DI controller reverses.
            psi_c = math.remainder(psi_c + math.pi, 2.0 * math.pi)
        return GuidanceCommand(x_m + ox, y_m + oy, psi_c,
                               speed_command(v_x, v_y), v_x, v_y, False, len(self.hazards))
