"""The guidance core's configuration: the avoidance choices and the validated parameters.

Pure: no rclpy. ``rover_guidance.settings`` builds :class:`GuidanceConfig` from the node's
ParamSpecs (the only place a default is written).
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass


class GuidanceError(ValueError):
    """Invalid guidance configuration or input."""


class AvoidanceMode(enum.Enum):
    """How the avoidance potential (eqs. 32-33) remembers detected rough ground."""

    PAPER = 'paper'               # eqs. (32)-(33) as printed
    ORIGIN_FREE = 'origin_free'   # ours: one remembered point per detection episode
    REGION = 'region'             # ours (default): remembered points along the detected track


class Circulation(enum.Enum):
    """Which side the guidance circulates around a detected region, and how strongly."""

    FIXED = 'fixed'                   # ours (earlier): side fixed at the onset, full strength
    GOAL_DIRECTED = 'goal_directed'   # ours (default): toward the goal's side, fading behind


class LookaheadNorm(enum.Enum):
    """The distance the lookahead of eqs. (27)-(28) uses."""

    PER_AXIS = 'per_axis'     # eqs. (27)-(28) as printed: |x - x_d| and |y - y_d| separately
    EUCLIDEAN = 'euclidean'   # ours: |X - X_d| for both axes (keeps x_c - x parallel to v)


@dataclass(frozen=True, kw_only=True)
class GuidanceConfig:
    """Guidance parameters; every field is required.

    The defaults are those of ``rover_guidance.settings.GUIDANCE_SPECS``, defined there once
    (``default_config()`` builds them).
    """

    goal_x_m: float                 # paper Table II: destination x_d
    goal_y_m: float                 # paper Table II
    c_s: float                      # paper Table II
    l_s: float                      # paper Table II
    obstacle_c_r: float             # paper Table II (obstacle = mapped landmark)
    obstacle_l_r: float             # paper Table II
    hazard_c_r: float               # paper Table V
    hazard_l_r: float               # paper Table V
    sigmoid_gamma: float            # paper Table V (printed alpha)
    sigmoid_z_bar: float            # paper Table V
    hazard_initial_x_m: float       # paper Table V
    hazard_initial_y_m: float       # paper Table V
    hazard_distance_r_m: float      # ours: R of eqs. (32)-(33)
    mode: AvoidanceMode             # ours: REGION (ORIGIN_FREE, PAPER selectable)
    circulation_gain: float         # ours: tangential / radial ratio of the hazard field
    circulation: Circulation        # ours: GOAL_DIRECTED (FIXED = side fixed at onset)
    circulation_cluster_gap_m: float  # ours (issue 17): hazards this close: one obstacle
    circulation_cluster_flips: int  # ours (issue 17): side flips around one such obstacle
    backout_circulation_gain: float  # ours (issue 17): tangent of the held side while backing out
    default_side: int               # ours: +1 deviate to the right (hazard passes on the left)
    lookahead_norm: LookaheadNorm   # ours: EUCLIDEAN (PER_AXIS = printed)
    goal_tolerance_m: float         # ours: success radius (judged on the truth)
    goal_stop_radius_m: float       # ours: hold once the estimate is this close (<= tol.)
    goal_capture_radius_m: float    # ours: hazard field cannot stop progress this close
    capture_goal_scale_m: float     # ours (issue 17): line-of-sight cone rule near the goal
    approach_speed_floor_mps: float  # ours: floor on |v| exp(-1/d) of (27)-(28); 0: printed
    hazard_merge_radius_m: float    # ours: an onset this close to a known hazard re-arms it
    hazard_point_spacing_m: float   # ours: REGION: a new point this far from the others
    hazard_inflation_m: float       # ours: REGION: radius of the disc around each point
    hazard_max_points: int          # ours: REGION: bound on remembered points (oldest kept)
    hazard_episode_gap_s: float     # ours: REGION: a shorter detection gap: same episode
    dt_s: float                     # paper Table II: guidance period (for the episode gap)
    max_speed_mps: float            # ours: cap on |v| of eqs. (23)-(24) (0 = no cap)
    reverse_while_detected: bool    # ours: back out of rough terrain instead of turning in it

    def __post_init__(self) -> None:
        for name in ('goal_x_m', 'goal_y_m', 'hazard_initial_x_m', 'hazard_initial_y_m'):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v):
                raise GuidanceError(f'{name} must be finite, got {v!r}')
        for name in ('c_s', 'l_s', 'obstacle_l_r', 'hazard_l_r', 'sigmoid_gamma',
                     'hazard_distance_r_m', 'goal_tolerance_m', 'goal_stop_radius_m',
                     'hazard_point_spacing_m', 'dt_s'):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0.0:
                raise GuidanceError(f'{name} must be a finite number > 0, got {v!r}')
        for name in ('obstacle_c_r', 'hazard_c_r', 'sigmoid_z_bar', 'circulation_gain',
                     'circulation_cluster_gap_m', 'backout_circulation_gain',
                     'hazard_merge_radius_m', 'max_speed_mps', 'goal_capture_radius_m',
                     'capture_goal_scale_m',
                     'approach_speed_floor_mps', 'hazard_inflation_m', 'hazard_episode_gap_s'):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0.0:
                raise GuidanceError(f'{name} must be a finite number >= 0, got {v!r}')
        if self.goal_stop_radius_m > self.goal_tolerance_m:
            raise GuidanceError(f'goal_stop_radius_m ({self.goal_stop_radius_m}) must not exceed '
                                f'goal_tolerance_m ({self.goal_tolerance_m})')
        if (not isinstance(self.hazard_max_points, int) or isinstance(self.hazard_max_points, bool)
                or self.hazard_max_points < 1):
            raise GuidanceError(f'hazard_max_points must be an integer >= 1, '
                                f'got {self.hazard_max_points!r}')
        if (not isinstance(self.circulation_cluster_flips, int)
                or isinstance(self.circulation_cluster_flips, bool)
                or self.circulation_cluster_flips < 0):
            raise GuidanceError(f'circulation_cluster_flips must be an integer >= 0, '
                                f'got {self.circulation_cluster_flips!r}')
        if self.default_side not in (-1, 1):
            raise GuidanceError('default_side must be +1 or -1')
        if not isinstance(self.mode, AvoidanceMode):
            raise GuidanceError(f'mode must be an AvoidanceMode, got {self.mode!r}')
        if not isinstance(self.circulation, Circulation):
            raise GuidanceError(f'circulation must be a Circulation, got {self.circulation!r}')
        if not isinstance(self.lookahead_norm, LookaheadNorm):
            raise GuidanceError(f'lookahead_norm must be a LookaheadNorm, '
                                f'got {self.lookahead_norm!r}')
