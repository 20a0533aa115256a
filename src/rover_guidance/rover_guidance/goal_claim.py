"""The honest goal claim and re-localisation (ours, beyond the paper; issue 17). Pure: no rclpy.

The paper's "goal reached" is the estimate within the tolerance. Here the claim also needs the
SLAM covariance ``P_xy``: the goal is **reached** when the estimate is within the stop radius
and the true position is within ``claim_radius_m`` of the goal with probability >=
``confidence`` (the parameter ``claim_confidence``, ours: 0.99) under the estimate's Gaussian
N(p_hat, P_xy). The issue's wording is 95 %; at 0.95 a calibrated filter must be wrong about
one marginal claim in twenty, and it was: 4 false claims in 133 claims on 200 long worlds
(docs/results.md), and 0 of 76 at 0.99. ``claim_radius_m`` = 0.35 m is the success radius of the
metrics (tolerance 0.3 m + 0.05 m). Two rules compute that (``claim_rule``):

* ``probability`` (ours, the default): :func:`probability_within_m`, the Gaussian mass of the
  disc of radius ``claim_radius_m`` around the goal, computed exactly (a 1-D quadrature along
  the ellipse's major axis of the exact normal CDF across it), >= ``confidence``;
* ``radius`` (ours, the first cut): ``d + r95 <= claim_radius_m`` with ``r95`` the 95 %
  position radius (:func:`radius95_m`: ``sqrt(chi2_2(0.95) lambda_max(P_xy))``, the circle that
  holds the 95 % ellipse). It implies the first at 0.95 (the disc of radius r95 around the
  estimate holds >= 95 % and lies inside the goal disc) but is stricter: a thin ellipse, as
  dead reckoning leaves across the track, holds 95 % in a 1.96-sigma strip, not 2.45 sigma.

When the rule fails at ``goal_stop_radius_m`` but holds nearer the goal, down to
``min_stop_radius_m`` (with the estimate's offset along either axis of the ellipse, the worse
of the two), the rover drives closer: its stop radius (:attr:`GoalClaim.stop_radius_m`, which
the guidance holds at) shrinks to the largest radius at which the rule holds (a bisection).
The radius is chosen with a margin (``stop_sigma_scale``, the parameter
``claim_stop_sigma_scale``, ours: 2): the rule must hold there with the position sigmas scaled
by it, or the rover drives on, down to ``min_stop_radius_m`` if the scaled rule holds nowhere
but the rule itself holds there. A claim at the very edge of what the covariance allows was
false whenever the filter was far in its tail (seed 53's standard worlds 24 and 35, heading 5
sigma off: docs/results.md); the claim itself is still judged with the filter's covariance.
The covariance's principal axes (:func:`principal_axes`) are decomposed once per step and
shared by every quadrature of that step.

**Re-localisation** (a named behaviour): when the estimate is at the goal but the claim fails,
the rover drives toward the mapped landmark nearest to it until its estimate is within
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
from typing import NamedTuple, Sequence

import numpy as np

CHI2_2_95 = 5.991464547107979   # chi^2(2) 95 % quantile
CLAIM_RULES = ('probability', 'radius')
_GL_NODES, _GL_WEIGHTS = (tuple(float(x) for x in a) for a in np.polynomial.legendre.leggauss(64))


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


class PrincipalAxes(NamedTuple):
    """Principal axes of a 2x2 covariance: the major axis (cos, sin) and both sigmas [m]."""

    cos: float
    sin: float
    sigma1_m: float   # along the major axis (the larger)
    sigma2_m: float   # across it


def principal_axes(p_xx: float, p_xy: float, p_yy: float) -> PrincipalAxes:
    """Eigen-decomposition of ``[[p_xx, p_xy], [p_xy, p_yy]]`` (negative eigenvalues as 0)."""
    half_tr, half_diff = 0.5 * (p_xx + p_yy), 0.5 * (p_xx - p_yy)
    root = math.hypot(half_diff, p_xy)
    lam1, lam2 = max(0.0, half_tr + root), max(0.0, half_tr - root)
    theta = 0.5 * math.atan2(2.0 * p_xy, p_xx - p_yy)   # the major axis
    return PrincipalAxes(math.cos(theta), math.sin(theta), math.sqrt(lam1), math.sqrt(lam2))


def probability_within_m(dx_m: float, dy_m: float, p_xx: float, p_xy: float, p_yy: float,
                         radius_m: float, *, axes: PrincipalAxes | None = None) -> float:
    """P(|p - g| <= radius_m) for p ~ N(g + (dx, dy), [[p_xx, p_xy], [p_xy, p_yy]]) (ours).

    In the ellipse's principal axes (sigma_1 >= sigma_2, offset (m_1, m_2)) the mass of the disc
    is ``int phi((u - m_1) / s_1) / s_1 [Phi((h - m_2) / s_2) - Phi((-h - m_2) / s_2)] du`` with
    ``h = sqrt(R^2 - u^2)``, over the part of [-R, R] within 9 sigma_1 of m_1 (64-point
    Gauss-Legendre). Closed forms it meets: ``1 - exp(-R^2 / 2 s^2)`` when isotropic and centred,
    ``Phi((R - m) / s) - Phi((-R - m) / s)`` when the ellipse is a segment (sigma_2 = 0).
    ``axes``: :func:`principal_axes` of this covariance, when the caller has it already.
    """
    r = float(radius_m)
    if not r > 0.0:
        return 0.0
    if axes is None:
        axes = principal_axes(p_xx, p_xy, p_yy)
    c, s = axes.cos, axes.sin
    return _disc_mass(c * dx_m + s * dy_m, -s * dx_m + c * dy_m, axes, r)


_SQRT2 = math.sqrt(2.0)
_SQRT_2PI = math.sqrt(2.0 * math.pi)


def _disc_mass(m1: float, m2: float, axes: PrincipalAxes, r: float) -> float:
    """Return the mass of the disc of radius ``r`` > 0 with the offset (m1, m2) in ``axes``."""
    s1, s2 = axes.sigma1_m, axes.sigma2_m
    if s1 <= 1e-12 * r:   # a point
        return 1.0 if math.hypot(m1, m2) <= r else 0.0
    lo, hi = max(-r, m1 - 9.0 * s1), min(r, m1 + 9.0 * s1)
    if lo >= hi:
        return 0.0
    half, mid = 0.5 * (hi - lo), 0.5 * (hi + lo)
    segment = s2 <= 1e-12 * r
    erfc, exp, sqrt = math.erfc, math.exp, math.sqrt
    rr = r * r
    total = 0.0
    for x, w in zip(_GL_NODES, _GL_WEIGHTS):
        u = mid + half * x
        h = sqrt(max(0.0, rr - u * u))
        if segment:
            across = 1.0 if abs(m2) <= h else 0.0
        else:   # Phi((h - m2) / s2) - Phi((-h - m2) / s2)
            across = 0.5 * erfc(-((h - m2) / s2) / _SQRT2) - 0.5 * erfc(-((-h - m2) / s2) / _SQRT2)
        z = (u - m1) / s1
        total += w * exp(-0.5 * z * z) * across
    return min(1.0, max(0.0, total * half / (s1 * _SQRT_2PI)))


def _claim_holds_at(distance_m: float, axes: PrincipalAxes, radius_m: float, confidence: float,
                    order: list[int]) -> bool:
    """Whether the claim holds with the estimate ``distance_m`` off the goal (the worse case).

    The offset lies along either axis of the ellipse; both must hold (``min(P_1, P_2) >=
    confidence``). The axis in ``order[0]`` is tried first, and the one that fails goes first
    next time, so a failing distance usually costs one quadrature.
    """
    c, s = axes.cos, axes.sin
    for k in tuple(order):
        dx, dy = (distance_m * c, distance_m * s) if k == 0 else (-distance_m * s, distance_m * c)
        if not _disc_mass(c * dx + s * dy, -s * dx + c * dy, axes, radius_m) >= confidence:
            if order[0] != k:
                order.reverse()
            return False
    return True


@dataclass(frozen=True, kw_only=True)
class ClaimConfig:
    """Parameters of the goal claim (defaults in ``rover_guidance.settings.GUIDANCE_SPECS``)."""

    goal_x_m: float
    goal_y_m: float
    goal_stop_radius_m: float     # the estimate holds this close to the goal
    min_stop_radius_m: float      # ... or closer, down to this, for a certain claim
    claim_radius_m: float         # truth within this at `confidence` for a claim; 0 = the paper's
    relocalise_attempts: int      # detours to a landmark before "uncertain"; 0 = none
    relocalise_range_m: float     # a detour ends this close (by the estimate) to its landmark
    relocalise_timeout_s: float   # ... or after this long
    dt_s: float
    stop_sigma_scale: float           # the stop radius as if the sigmas were this much larger
    claim_rule: str = 'probability'   # 'probability' (exact Gaussian mass) | 'radius' (d + r95)
    confidence: float = 0.99          # rule 'probability': P(truth within claim_radius_m) >= this

    def __post_init__(self) -> None:
        if self.claim_rule not in CLAIM_RULES:
            raise ValueError(f'claim_rule must be one of {CLAIM_RULES}, got {self.claim_rule!r}')
        if not 0.5 <= self.confidence < 1.0:
            raise ValueError(f'confidence must be in [0.5, 1), got {self.confidence!r}')
        if not 1.0 <= self.stop_sigma_scale <= 10.0:
            raise ValueError(f'stop_sigma_scale must be in [1, 10], got {self.stop_sigma_scale!r}')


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
        dx, dy = x_m - cfg.goal_x_m, y_m - cfg.goal_y_m
        d = math.hypot(dx, dy)
        r95 = 0.0 if cov_xy is None else radius95_m(*cov_xy)
        self.stop_radius_m = cfg.goal_stop_radius_m
        axes = None   # the covariance's principal axes, once per step (rule 'probability')
        if cfg.claim_radius_m > 0.0 and d <= cfg.goal_stop_radius_m:
            if cov_xy is not None and cfg.claim_rule == 'probability':
                axes = principal_axes(*cov_xy)
            # beyond goal_stop_radius_m the stop radius (<= it) changes nothing
            self.stop_radius_m = self._stop_radius(r95, cov_xy, axes)
        if d > self.stop_radius_m:
            return self.target
        if cfg.claim_radius_m <= 0.0 or self._certain(dx, dy, d, r95, cov_xy, axes):
            self.status, self.radius95_m = GoalStatus.REACHED, r95
        elif self.attempts < cfg.relocalise_attempts and landmarks_xy:
            self.attempts += 1
            self._leg_steps = 0
            lx, ly = min(landmarks_xy, key=lambda p: math.hypot(p[0] - x_m, p[1] - y_m))
            self.status, self.target = GoalStatus.RELOCALISING, (float(lx), float(ly))
        else:
            self.status, self.radius95_m = GoalStatus.UNCERTAIN, r95
        return self.target

    def _certain(self, dx: float, dy: float, d: float, r95: float,
                 cov_xy: tuple[float, float, float] | None,
                 axes: PrincipalAxes | None) -> bool:
        cfg = self.config
        if cov_xy is None:
            return d <= cfg.claim_radius_m
        if cfg.claim_rule == 'radius':
            return d + r95 <= cfg.claim_radius_m
        return probability_within_m(dx, dy, *cov_xy, cfg.claim_radius_m,
                                    axes=axes) >= cfg.confidence

    def _stop_radius(self, r95: float, cov_xy: tuple[float, float, float] | None,
                     axes: PrincipalAxes | None) -> float:
        """Return the stop radius in [min_stop, goal_stop]: where the claim holds with margin.

        The largest radius at which the claim holds with the sigmas scaled by
        ``stop_sigma_scale`` (a margin against a filter more confident than it should be);
        if that holds nowhere in the interval but the claim itself holds at min_stop, min_stop
        (as close as the rover goes). Else goal_stop: the claim then fails there (re-localise,
        or uncertain). ``axes``: the principal axes of ``cov_xy`` (rule 'probability'). Each
        distance tries first the axis of the offset that failed last (:func:`_claim_holds_at`):
        at most 44 quadratures per scale, about 33 when it bisects
        (``bench/bench_goal_claim.py``), with the same result as both always.
        """
        cfg = self.config
        lo_r, hi_r = cfg.min_stop_radius_m, cfg.goal_stop_radius_m
        if cov_xy is None:
            return hi_r
        k = cfg.stop_sigma_scale
        if cfg.claim_rule == 'radius':
            slack = cfg.claim_radius_m - k * r95
            if lo_r <= slack:
                return min(hi_r, slack)
            return lo_r if lo_r <= cfg.claim_radius_m - r95 else hi_r
        if axes is None:
            axes = principal_axes(*cov_xy)
        radius, confidence = float(cfg.claim_radius_m), cfg.confidence
        wide = axes._replace(sigma1_m=k * axes.sigma1_m, sigma2_m=k * axes.sigma2_m)
        order = [0, 1]

        def ok(dist: float) -> bool:
            return _claim_holds_at(dist, wide, radius, confidence, order)
        if ok(hi_r):
            return hi_r
        if not ok(lo_r):
            return lo_r if k != 1.0 and _claim_holds_at(
                lo_r, axes, radius, confidence, [0, 1]) else hi_r
        for _ in range(20):   # bisection to 1e-7 of the 0.1 m interval
            mid = 0.5 * (lo_r + hi_r)
            lo_r, hi_r = (mid, hi_r) if ok(mid) else (lo_r, mid)
        return lo_r
