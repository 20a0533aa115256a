"""The honest goal claim and re-localisation (ours, beyond the paper; issue 17). Pure: no rclpy.

The paper's "goal reached" is the estimate within the tolerance. Here the claim also needs the
SLAM covariance: with ``d`` the estimated distance to the goal and ``r95`` the 95 % position
radius (:func:`radius95_m`: ``sqrt(chi2_2(0.95) lambda_max(P_xy))``, the circle that holds
the 95 % ellipse), the goal is **reached** when ``d <= goal_stop_radius_m`` and
``d + r95 <= claim_radius_m``; the true position is then within ``claim_radius_m`` of the
goal with probability >= 95 % for a consistent filter. ``claim_radius_m`` = 0.35 m is the
success radius of the metrics (tolerance 0.3 m + 0.05 m). When ``r95`` leaves less than
``goal_stop_radius_m`` but at least ``min_stop_radius_m`` of slack, the rover drives closer:
its stop radius (:attr:`GoalClaim.stop_radius_m`, which the guidance holds at) shrinks to
``claim_radius_m - r95``.

**Re-localisation** (a named behaviour): when the estimate is at the goal but ``r95`` is too
large, the rover drives toward the mapped landmark nearest to it until its estimate is within
``relocalise_range_m`` of it (the landmark is then ahead, in range and in the field of view,
and re-observed all the way), then returns to the goal; at most ``relocalise_attempts``
detours, each bounded by ``relocalise_timeout_s``. If the claim is still not certain, the
status is **uncertain** and the rover holds there: the run ends as
``goal reached, uncertain (95 % radius X m)``, never a success claim.
"""
from __future__ import annotations

import enum
import math
from dataclasses import dataclass
from typing import Sequence

CHI2_2_95 = 5.991464547107979   # chi^2(2) 95 % quantile


class GoalStatus(enum.IntEnum):
    """The guidance's goal claim (``Velocity.goal_status``, ``messages.GOAL_STATUSES``)."""

    DRIVING = 0
    REACHED = 1
    RELOCALISING = 2
    UNCERTAIN = 3


def radius95_m(p_xx: float, p_xy: float, p_yy: float) -> float:
    """95 % position radius ``sqrt(chi2_2(0.95) lambda_max(P_xy))`` [m] of a 2x2 covariance."""
    half_tr, half_diff = 0.5 * (p_xx + p_yy), 0.5 * (p_xx - p_yy)
    lam = half_tr + math.sqrt(half_diff * half_diff + p_xy * p_xy)
    return math.sqrt(CHI2_2_95 * max(0.0, lam))


@dataclass(frozen=True, kw_only=True)
class ClaimConfig:
    """Parameters of the goal claim (defaults in ``rover_guidance.settings.GUIDANCE_SPECS``)."""

    goal_x_m: float
    goal_y_m: float
    goal_stop_radius_m: float     # the estimate holds this close to the goal
    min_stop_radius_m: float      # ... or closer, down to this, for a certain claim
    claim_radius_m: float         # d + r95 <= this for a certain claim; 0 = the paper's claim
    relocalise_attempts: int      # detours to a landmark before "uncertain"; 0 = none
    relocalise_range_m: float     # a detour ends this close (by the estimate) to its landmark
    relocalise_timeout_s: float   # ... or after this long
    dt_s: float


class GoalClaim:
    """The claim's state machine; :meth:`update` once per step, before the guidance steps.

    It returns the point the guidance steers to: the goal, or the landmark of a detour.
    """

    def __init__(self, config: ClaimConfig) -> None:
        self.config = config
        self.status = GoalStatus.DRIVING
        self.target: tuple[float, float] = (config.goal_x_m, config.goal_y_m)
        self.attempts = 0
        self.radius95_m: float | None = None   # at the claim (reached or uncertain)
        self.stop_radius_m = config.goal_stop_radius_m   # where the guidance holds
        self._leg_steps = 0

    @property
    def holding(self) -> bool:
        """The claim is final (reached or uncertain): the rover holds."""
        return self.status in (GoalStatus.REACHED, GoalStatus.UNCERTAIN)

    def update(self, x_m: float, y_m: float, cov_xy: tuple[float, float, float] | None,
               landmarks_xy: Sequence[tuple[float, float]]) -> tuple[float, float]:
        """Take the step's estimate (position, covariance xx, xy, yy, map); return the target."""
        cfg = self.config
        if self.holding:
            return self.target
        if self.status is GoalStatus.RELOCALISING:
            self._leg_steps += 1
            tx, ty = self.target
            if (math.hypot(x_m - tx, y_m - ty) <= cfg.relocalise_range_m
                    or self._leg_steps * cfg.dt_s >= cfg.relocalise_timeout_s):
                self.status, self.target = GoalStatus.DRIVING, (cfg.goal_x_m, cfg.goal_y_m)
            return self.target
        d = math.hypot(x_m - cfg.goal_x_m, y_m - cfg.goal_y_m)
        r95 = 0.0 if cov_xy is None else radius95_m(*cov_xy)
        slack = cfg.claim_radius_m - r95
        self.stop_radius_m = cfg.goal_stop_radius_m
        if cfg.claim_radius_m > 0.0 and cfg.min_stop_radius_m <= slack:
            self.stop_radius_m = min(cfg.goal_stop_radius_m, slack)
        if d > self.stop_radius_m:
            return self.target
        if cfg.claim_radius_m <= 0.0 or d + r95 <= cfg.claim_radius_m:
            self.status, self.radius95_m = GoalStatus.REACHED, r95
        elif self.attempts < cfg.relocalise_attempts and landmarks_xy:
            self.attempts += 1
            self._leg_steps = 0
            lx, ly = min(landmarks_xy, key=lambda p: math.hypot(p[0] - x_m, p[1] - y_m))
            self.status, self.target = GoalStatus.RELOCALISING, (float(lx), float(ly))
        else:
            self.status, self.radius95_m = GoalStatus.UNCERTAIN, r95
        return self.target
