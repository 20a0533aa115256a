"""Potential-field guidance, paper eqs. (21)-(28), with the moving repulsive potential (32)-(36).

Pure core: no rclpy. Positions in the map frame [m]; the velocity field is in m/s.

Two forms of the moving repulsive potential after detection, chosen by ``AvoidanceMode``:

* ``PAPER`` -- eqs. (32)-(36) exactly as printed: the centre ``X_i = (X + R u_psi) / f``
  with the current pose, recomputed every step once the rough terrain has been detected
  (``[100, 100]`` before), ``L_ri = L_r f``. Dividing a map position by f makes the
  potential depend on where the map origin is.
* ``ORIGIN_FREE`` (ours, default) -- ``X_i = X_det + (R / f) u_psi_det``: the centre sits
  ahead of the pose at the detection onset, at a distance that shrinks to R as f -> 1
  (the "approaching" behaviour the paper describes), independent of the map origin. f is the
  largest value seen during the detection episode, and the hazard stays in the map after
  the episode ends (a remembered rough spot). A circulation term (ours) rotates part of the
  repulsive gradient by 90 degrees, toward the side away from the goal line, so that a
  hazard straight ahead of the goal does not create a stall (local minimum).
* ``REGION`` (ours, default) -- hazards are regions, not points. While the detection holds,
  the origin-free centre of eqs. (32)-(33), ``P_k = X_k + (R / f_k) u_psi_k``, is remembered at
  every step (thinned to ``hazard_point_spacing_m``), each with its own ``f_k`` of eq. (34)
  (floored at 0.5, its value at the threshold z_bar, while the hysteretic detection holds).
  A region is the union of discs of radius ``hazard_inflation_m`` around its points; its
  potential is eq. (35) measured from the region, i.e. from the nearest point:
  ``U_H = max_k C_r exp(-(|X - P_k| - r_infl) / (L_r f_k))``. The region grows with every
  re-entry, so a large rough disc is skirted point by point instead of crossed.

Goal capture (ours, each switchable back to the paper's form):

* goal-directed circulation: the tangential part turns toward the side on which the goal
  lies (with hysteresis) and fades out behind the hazard, ``(1 + cos phi) / 2``, where phi is
  the angle between the push and the direction away from the goal; with it the field has
  no zero next to a hazard (see :func:`circulation_weight`).
* goal capture: within ``goal_capture_radius_m`` of the goal, when the straight path to the
  goal is clear of every hazard point, the hazard field is limited to 2 d / radius times the
  steering field and may oppose the goal direction by at most half of it, so the distance to
  the goal
  strictly decreases there (no local minimum, no orbit behind the goal) while the hazard
  still deflects sideways; the limit is relaxed smoothly between one and two capture radii
  and as the path to the goal nears a hazard point (see :func:`goal_capture`).
* approach-speed floor: the look-ahead ``|v| exp(-1/d)`` of eqs. (27)-(28) (a velocity with
  (27)'s implicit 1 s) is raised to at least ``approach_speed_floor_mps``, so the asymptotic
  approach of the printed form becomes a bounded one.
* stop radius: the rover holds once the estimate is within ``goal_stop_radius_m`` of the goal
  (smaller than ``goal_tolerance_m``, which is what success is judged by), so that a few cm of
  SLAM error do not leave the true pose outside the tolerance.
"""
from __future__ import annotations

import enum
import math
from collections import deque
from dataclasses import dataclass, field
from typing import NamedTuple, Sequence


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


def steering_potential(x_m: float, y_m: float, x_d_m: float, y_d_m: float, *, c_s: float,
                       l_s: float) -> float:
    """Eq. (21): ``U_s = C_s sqrt(|X - X_d|^2 + L_s)``."""
    return c_s * math.sqrt((x_m - x_d_m) ** 2 + (y_m - y_d_m) ** 2 + l_s)


def steering_gradient(x_m: float, y_m: float, x_d_m: float, y_d_m: float, *, c_s: float,
                      l_s: float) -> tuple[float, float]:
    """Gradient of eq. (21): ``C_s (X - X_d) / sqrt(|X - X_d|^2 + L_s)``."""
    dx, dy = x_m - x_d_m, y_m - y_d_m
    k = c_s / math.sqrt(dx * dx + dy * dy + l_s)
    return k * dx, k * dy


def repulsive_potential(x_m: float, y_m: float, x_j_m: float, y_j_m: float, *, c_r: float,
                        l_r: float) -> float:
    """Eqs. (22)/(35): ``U_R = C_r exp(-|X - X_j| / L_r)``."""
    return c_r * math.exp(-math.hypot(x_m - x_j_m, y_m - y_j_m) / l_r)


def repulsive_gradient(x_m: float, y_m: float, x_j_m: float, y_j_m: float, *, c_r: float,
                       l_r: float) -> tuple[float, float]:
    """Gradient of eq. (22): ``-(C_r / L_r) exp(-d / L_r) (X - X_j) / d``; zero at the centre."""
    dx, dy = x_m - x_j_m, y_m - y_j_m
    d = math.hypot(dx, dy)
    if d == 0.0:
        return 0.0, 0.0
    k = -c_r / l_r * math.exp(-d / l_r) / d
    return k * dx, k * dy


def sigmoid_gain(z_t1_hat: float, *, gamma: float, z_bar: float) -> float:
    """Eq. (34): ``f = 1 / (1 + exp(-gamma (|z_t1_hat| - z_bar)))`` in (0, 1)."""
    arg = -gamma * (abs(z_t1_hat) - z_bar)
    if arg > 700.0:
        return 1.0 / (1.0 + math.exp(700.0))
    return 1.0 / (1.0 + math.exp(arg))


def moving_centre_paper(x_m: float, y_m: float, psi_rad: float, *, r_m: float,
                        f: float) -> tuple[float, float]:
    """Eqs. (32)-(33) as printed: ``x_i = (x + R cos psi) / f``, ``y_i = (y + R sin psi) / f``."""
    return (x_m + r_m * math.cos(psi_rad)) / f, (y_m + r_m * math.sin(psi_rad)) / f


def moving_centre_origin_free(x_m: float, y_m: float, psi_rad: float, *, r_m: float,
                              f: float) -> tuple[float, float]:
    """Ours: ``X_i = X + (R / f) [cos psi, sin psi]`` ((32)-(33) when the origin is at X)."""
    return x_m + r_m / f * math.cos(psi_rad), y_m + r_m / f * math.sin(psi_rad)


def lookahead_factor(distance_m: float) -> float:
    """Factor ``exp(-1 / |x - x_d|)`` of eqs. (27)-(28); its limit 0 at the goal."""
    if distance_m <= 0.0:
        return 0.0
    return math.exp(-1.0 / distance_m)


def heading_command(v_x: float, v_y: float) -> float:
    """Eq. (26), four-quadrant: ``psi_c = atan2(v_y, v_x)``."""
    return math.atan2(v_y, v_x)


def speed_command(v_x: float, v_y: float) -> float:
    """Eq. (25): ``v_c = sqrt(v_x^2 + v_y^2)``."""
    return math.hypot(v_x, v_y)


class HazardPoint(NamedTuple):
    """One remembered centre of eqs. (32)-(33) (origin-free form) with its f of eq. (34)."""

    x_m: float
    y_m: float
    f: float


def region_nearest(x_m: float, y_m: float, points: Sequence[HazardPoint], *,
                   l_r: float, inflation_m: float) -> int:
    """Index of the point whose potential (35) dominates at X (the nearest, for equal f)."""
    best, best_e = -1, -math.inf
    for i, p in enumerate(points):
        e = -(math.hypot(x_m - p.x_m, y_m - p.y_m) - inflation_m) / (l_r * p.f)
        if e > best_e:
            best, best_e = i, e
    return best


def region_potential(x_m: float, y_m: float, points: Sequence[HazardPoint], *, c_r: float,
                     l_r: float, inflation_m: float) -> float:
    """Ours: eq. (35) from the region, ``max_k C_r exp(-(|X - P_k| - r_infl) / (L_r f_k))``."""
    if not points:
        return 0.0
    p = points[region_nearest(x_m, y_m, points, l_r=l_r, inflation_m=inflation_m)]
    return c_r * math.exp(-(math.hypot(x_m - p.x_m, y_m - p.y_m) - inflation_m) / (l_r * p.f))


def region_gradient(x_m: float, y_m: float, points: Sequence[HazardPoint], *, c_r: float,
                    l_r: float, inflation_m: float) -> tuple[float, float]:
    """Gradient of :func:`region_potential` (that of the dominating point; zero on a point)."""
    if not points:
        return 0.0, 0.0
    p = points[region_nearest(x_m, y_m, points, l_r=l_r, inflation_m=inflation_m)]
    c_infl = c_r * math.exp(inflation_m / (l_r * p.f))
    return repulsive_gradient(x_m, y_m, p.x_m, p.y_m, c_r=c_infl,
                              l_r=l_r * p.f)


def circulation_weight(push_x: float, push_y: float, goal_x: float, goal_y: float) -> float:
    """Ours: the weight ``(1 + cos phi) / 2`` of the circulation term.

    phi is the angle between the push and the direction away from the goal: 1 where the
    hazard pushes straight away from the goal (the stall of a pure gradient field), 0 where
    it already pushes toward the goal (behind the hazard, where a side switch must not make
    the heading chatter). 0.5 for zero-length input.
    """
    n_p, n_g = math.hypot(push_x, push_y), math.hypot(goal_x, goal_y)
    if n_p == 0.0 or n_g == 0.0:
        return 0.5
    cos_phi = -(push_x * goal_x + push_y * goal_y) / (n_p * n_g)
    return 0.5 * (1.0 + cos_phi)


SIDE_SWITCH_SIN = 0.5   # ours: the goal-directed side flips only when |sin phi| >= 0.5 (30 deg)


def goal_side(push_x: float, push_y: float, goal_x: float, goal_y: float,
              current: int) -> int:
    """Ours: the side of the circulation (+1 = CCW rotation of the push).

    The side whose tangent has a positive component toward the goal; keeps ``current``
    unless the other side wins by |sin phi| >= 0.5.
    """
    n_p, n_g = math.hypot(push_x, push_y), math.hypot(goal_x, goal_y)
    if n_p == 0.0 or n_g == 0.0:
        return current
    # CCW tangent (-p_y, p_x) dotted with the goal direction, normalised: sin phi up to sign
    s = (-push_y * goal_x + push_x * goal_y) / (n_p * n_g)
    if abs(s) >= SIDE_SWITCH_SIN:
        return 1 if s > 0.0 else -1
    return current


def smoothstep(t: float) -> float:
    """``3t^2 - 2t^3`` on [0, 1], clamped outside."""
    t = min(1.0, max(0.0, t))
    return t * t * (3.0 - 2.0 * t)


GOAL_DOMINANCE = 0.5   # ours: inside the capture radius the hazard field opposes <= 0.5 |U_s'|
GOAL_HAZARD_RATIO = 2.0  # ours: ... and its size is <= 2 (d / radius) |U_s'| (the rover stays
#                          within atan(2 / (1 - 0.5)) = 76 deg of the goal direction, less nearer)


CAPTURE_CLEAR_M = (0.45, 0.7)  # ours: the goal capture acts fully once the straight path to the
#                                goal passes >= 0.7 m from every hazard point, not at all < 0.45 m


def segment_distance(px: float, py: float, ax: float, ay: float, bx: float, by: float) -> float:
    """Distance from P to the segment AB."""
    dx, dy = bx - ax, by - ay
    n2 = dx * dx + dy * dy
    t = 0.0 if n2 == 0.0 else min(1.0, max(0.0, ((px - ax) * dx + (py - ay) * dy) / n2))
    return math.hypot(px - ax - t * dx, py - ay - t * dy)


def line_of_sight_weight(x_m: float, y_m: float, goal_x_m: float, goal_y_m: float,
                         points: Sequence[tuple[float, float]], *,
                         clear_m: tuple[float, float] = CAPTURE_CLEAR_M) -> float:
    """Ours: the line-of-sight weight of the goal capture.

    1 when the straight path to the goal keeps ``clear_m[1]`` from every hazard point,
    0 when it passes within ``clear_m[0]`` of one (smoothstep between; 1 with no points).
    """
    if not points:
        return 1.0
    d = min(segment_distance(px, py, x_m, y_m, goal_x_m, goal_y_m) for px, py in points)
    return smoothstep((d - clear_m[0]) / (clear_m[1] - clear_m[0]))


def goal_capture(h_x: float, h_y: float, goal_dx: float, goal_dy: float, steer_mps: float, *,
                 radius_m: float, dominance: float = GOAL_DOMINANCE,
                 ratio: float = GOAL_HAZARD_RATIO, weight: float = 1.0) -> tuple[float, float]:
    """Ours: near the goal, the goal attraction dominates the hazard field.

    ``(goal_dx, goal_dy)`` is the vector to the goal (length d) and ``steer_mps`` the size of
    the steering field there. For ``d <= radius_m`` the hazard field is first scaled down to a
    size of at most ``ratio * (d / radius_m) * steer_mps``, then its component along the goal
    direction is
    raised to at least ``-dominance * steer_mps``. So the distance to the goal decreases at
    every point inside the radius (no local minimum, no orbit), while the hazard still
    deflects the path sideways. Between ``radius_m`` and ``2 radius_m`` the limited field
    blends into the full one (smoothstep); beyond, and for ``radius_m == 0``, it is unchanged.
    ``weight`` in [0, 1] (the line of sight to the goal, :func:`line_of_sight_weight`) scales
    the limiting: 0 leaves the full field, so a region between the rover and the goal is
    still skirted.
    """
    d = math.hypot(goal_dx, goal_dy)
    if radius_m <= 0.0 or d == 0.0 or d >= 2.0 * radius_m or weight <= 0.0:
        return h_x, h_y
    cx, cy = h_x, h_y
    size = math.hypot(cx, cy)
    cap = ratio * min(1.0, d / radius_m) * steer_mps   # tighter toward the goal: no orbiting
    if size > cap:
        k = cap / size
        cx, cy = cx * k, cy * k
    ux, uy = goal_dx / d, goal_dy / d
    along = cx * ux + cy * uy
    floor = -dominance * steer_mps
    if along < floor:
        cx, cy = cx + (floor - along) * ux, cy + (floor - along) * uy
    w = (1.0 - smoothstep((d - radius_m) / radius_m)) * min(1.0, weight)
    return w * cx + (1.0 - w) * h_x, w * cy + (1.0 - w) * h_y


def lookahead_offset(v_x: float, v_y: float, factor_x: float, factor_y: float, *,
                     floor_mps: float) -> tuple[float, float]:
    """Position-command offset of eqs. (27)-(28), ``(v_x f_x, v_y f_y)``, floored.

    Raised along the same direction to a length of at least ``floor_mps`` (ours; 0 = as printed).
    """
    ox, oy = v_x * factor_x, v_y * factor_y
    n = math.hypot(ox, oy)
    if floor_mps > 0.0 and n < floor_mps:
        if n > 0.0:
            return ox * floor_mps / n, oy * floor_mps / n
        nv = math.hypot(v_x, v_y)
        if nv > 0.0:
            return v_x * floor_mps / nv, v_y * floor_mps / nv
    return ox, oy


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
    default_side: int               # ours: +1 deviate to the right (hazard passes on the left)
    lookahead_norm: LookaheadNorm   # ours: EUCLIDEAN (PER_AXIS = printed)
    goal_tolerance_m: float         # ours: success radius (judged on the truth)
    goal_stop_radius_m: float       # ours: hold once the estimate is this close (<= tol.)
    goal_capture_radius_m: float    # ours: hazard field cannot stop progress this close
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
                     'hazard_merge_radius_m', 'max_speed_mps', 'goal_capture_radius_m',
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
        if self.default_side not in (-1, 1):
            raise GuidanceError('default_side must be +1 or -1')
        if not isinstance(self.mode, AvoidanceMode):
            raise GuidanceError(f'mode must be an AvoidanceMode, got {self.mode!r}')
        if not isinstance(self.circulation, Circulation):
            raise GuidanceError(f'circulation must be a Circulation, got {self.circulation!r}')
        if not isinstance(self.lookahead_norm, LookaheadNorm):
            raise GuidanceError(f'lookahead_norm must be a LookaheadNorm, '
                                f'got {self.lookahead_norm!r}')


@dataclass
class Hazard:
    """A remembered hazard.

    ORIGIN_FREE: one moving repulsive potential (eqs. 32-36) anchored
    at a detection onset (``centre``). REGION: ``points`` remembered along the detected track.
    """

    anchor_x_m: float
    anchor_y_m: float
    anchor_psi_rad: float
    f: float
    side: int
    centre: tuple[float, float] = field(default=(0.0, 0.0))
    points: list[HazardPoint] = field(default_factory=list)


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


ENTRY_MIN_M = 0.06   # ours: REGION: shorter moves before an onset do not tell the entry direction


class PotentialGuidance:
    """Steering + obstacle + moving repulsive potentials -> position/heading command."""

    def __init__(self, *, config: GuidanceConfig) -> None:
        self.config = config
        self.hazards: list[Hazard] = []
        self._was_detected = False
        self._ever_detected = False
        self.goal_reached = False
        self.paper_centre: tuple[float, float] = (config.hazard_initial_x_m,
                                                  config.hazard_initial_y_m)
        self.paper_f = 0.0
        self._active: Hazard | None = None
        self._gap_steps = round(config.hazard_episode_gap_s / config.dt_s)
        self._side: int | None = None   # GOAL_DIRECTED: side of the one circulation
        self._episode_psi = 0.0
        self._episode_points: list[HazardPoint] = []   # REGION: this detection episode's points
        self._track: deque[tuple[float, float]] = deque(maxlen=max(3, 2 * self._gap_steps))
        self._quiet_steps = 0     # steps since the detection last held

    def hazard_points(self) -> list[tuple[float, float]]:
        """Return every remembered hazard point in the map [m] (the hazards topic).

        REGION: all region points; ORIGIN_FREE: one centre per hazard; PAPER: the moving
        centre once detection has occurred (none before).
        """
        mode = self.config.mode
        if mode is AvoidanceMode.PAPER:
            return [self.paper_centre] if self._ever_detected else []
        if mode is AvoidanceMode.ORIGIN_FREE:
            return [h.centre for h in self.hazards]
        return [(p.x_m, p.y_m) for h in self.hazards for p in h.points]

    def _point_count(self) -> int:
        return sum(len(h.points) for h in self.hazards)

    def _nearest_hazard(self, x: float, y: float) -> Hazard | None:
        """Return a known hazard within the merge radius of (x, y) (centre or region point)."""
        best, best_d = None, self.config.hazard_merge_radius_m
        for h in self.hazards:
            pts = [(p.x_m, p.y_m) for p in h.points] if h.points else [h.centre]
            for px, py in pts:
                d = math.hypot(x - px, y - py)
                if d <= best_d:
                    best, best_d = h, d
        return best

    # -- the moving repulsive potential -------------------------------------------------
    def _update_hazards(self, x: float, y: float, psi: float, z_t1_hat: float,
                        detected: bool) -> None:
        cfg = self.config
        f = sigmoid_gain(z_t1_hat, gamma=cfg.sigmoid_gamma, z_bar=cfg.sigmoid_z_bar)
        if cfg.mode is AvoidanceMode.PAPER:
            self._ever_detected = self._ever_detected or detected
            if self._ever_detected:
                self.paper_centre = moving_centre_paper(x, y, psi, r_m=cfg.hazard_distance_r_m,
                                                        f=f)
                self.paper_f = f
            return
        onset = detected and not self._was_detected
        if (onset and cfg.mode is AvoidanceMode.REGION and self._active is not None
                and self._quiet_steps < self._gap_steps
                and self._nearest_hazard(x, y) is self._active):
            onset = False   # REGION: a flicker shorter than the episode gap continues the episode
        if onset:
            self._active = self._nearest_hazard(x, y)
            self._episode_points = []
            self._episode_psi = self._interior_direction(x, y, psi, z_t1_hat)
        if onset and self._active is None:
            gx, gy = cfg.goal_x_m - x, cfg.goal_y_m - y
            hx, hy = math.cos(psi), math.sin(psi)
            cross = gx * hy - gy * hx  # > 0: hazard left of the goal direction -> deviate right
            if abs(cross) < 1e-3 * max(1e-9, math.hypot(gx, gy)):
                side = cfg.default_side
            else:
                side = 1 if cross > 0.0 else -1
            self.hazards.append(Hazard(x, y, psi, f, side))
            self._active = self.hazards[-1]
        if detected and self._active is not None:
            self._active.f = max(self._active.f, f)
            if cfg.mode is AvoidanceMode.REGION:
                self._add_region_point(self._active, x, y, self._episode_psi, f)
        for h in self.hazards:
            h.centre = moving_centre_origin_free(h.anchor_x_m, h.anchor_y_m, h.anchor_psi_rad,
                                                 r_m=cfg.hazard_distance_r_m, f=h.f)
        self._was_detected = detected
        self._quiet_steps = 0 if detected else self._quiet_steps + 1
        self._track.append((x, y))

    def _interior_direction(self, x: float, y: float, psi: float, z_t1_hat: float) -> float:
        """REGION: direction in which the region is assumed to extend from an onset at X.

        The direction of entry: over the last two episode gaps (~2 s) of estimated positions,
        from the mean of the oldest third (normal ground) to the mean of the newest third and
        X, when that moved >= ENTRY_MIN_M. Else
        (turning on the spot): toward the known hazard's nearest remembered point (the points
        lie inside the region), or, for a new hazard, the direction of travel told by the
        sign of the resistance estimate of eq. (12), ``z_t1 = (-R_x sgn(v) - ...) / m``: the
        heading when z_t1 <= 0 (resisting forward motion), its reverse when z_t1 > 0.
        """
        if len(self._track) >= 3:
            # averaged ends: one SLAM update can move the estimate by a few cm
            n = len(self._track) // 3
            old = list(self._track)[:n]
            new = list(self._track)[-n:] + [(x, y)]
            ex, ey = sum(p[0] for p in old) / len(old), sum(p[1] for p in old) / len(old)
            nx, ny = sum(p[0] for p in new) / len(new), sum(p[1] for p in new) / len(new)
            if math.hypot(nx - ex, ny - ey) >= ENTRY_MIN_M:
                return math.atan2(ny - ey, nx - ex)
        h = self._active
        if h is not None and h.points:
            q = min(h.points, key=lambda p: math.hypot(p.x_m - x, p.y_m - y))
            if (q.x_m, q.y_m) != (x, y):
                return math.atan2(q.y_m - y, q.x_m - x)
        if z_t1_hat > 0.0:
            return math.remainder(psi + math.pi, 2.0 * math.pi)
        return psi

    def _add_region_point(self, h: Hazard, x: float, y: float, psi: float, f: float) -> None:
        """REGION: remember the origin-free centre (32)-(33) of this step's position.

        It gets the episode's direction ``psi`` (not the current heading: a rover turning in
        place would otherwise ring itself in), unless a point is nearer than the spacing
        (checked against the region, and separately against this episode's points).
        """
        cfg = self.config
        # f of eq. (34) is 0.5 at the threshold |z| = z_bar; while the (hysteretic) detection
        # holds with |z| below it, f would put the centre up to R / f ~ 4 R ahead: floor it
        f = max(f, 0.5)
        p = HazardPoint(*moving_centre_origin_free(x, y, psi, r_m=cfg.hazard_distance_r_m, f=f), f)
        for points in (self._episode_points, h.points):
            if all(math.hypot(p.x_m - q.x_m, p.y_m - q.y_m) >= cfg.hazard_point_spacing_m
                   for q in points) and self._point_count() < cfg.hazard_max_points:
                points.append(p)

    def _hazard_field(self, x: float, y: float, detected: bool) -> tuple[float, float]:
        """Minus the gradient of the hazard potentials (35), plus our circulation term.

        REGION: while the detection holds, the field backs the rover out the way it came in
        (reverse of the episode's entry direction, with the size of the push of the episode's
        points) instead of pushing it between parts of a region or across it.
        """
        cfg = self.config
        vx = vy = 0.0
        if cfg.mode is AvoidanceMode.PAPER:
            if self._ever_detected:
                gx, gy = repulsive_gradient(x, y, *self.paper_centre, c_r=cfg.hazard_c_r,
                                            l_r=cfg.hazard_l_r * self.paper_f)
                vx, vy = -gx, -gy
            return vx, vy
        to_goal = cfg.goal_x_m - x, cfg.goal_y_m - y
        px = py = 0.0          # GOAL_DIRECTED: the summed radial push of every hazard
        for h in self.hazards:
            if cfg.mode is AvoidanceMode.REGION:
                if detected and self._episode_points:
                    if h is not self._active:
                        continue
                    # back out the way the rover came in: the size of the episode's push,
                    # along the reverse of the entry direction, no circulation
                    gx, gy = region_gradient(x, y, self._episode_points, c_r=cfg.hazard_c_r,
                                             l_r=cfg.hazard_l_r,
                                             inflation_m=cfg.hazard_inflation_m)
                    push = math.hypot(gx, gy)
                    vx -= push * math.cos(self._episode_psi)
                    vy -= push * math.sin(self._episode_psi)
                    continue
                if not h.points:
                    continue
                gx, gy = region_gradient(x, y, h.points, c_r=cfg.hazard_c_r, l_r=cfg.hazard_l_r,
                                         inflation_m=cfg.hazard_inflation_m)
            else:
                gx, gy = repulsive_gradient(x, y, *h.centre, c_r=cfg.hazard_c_r,
                                            l_r=cfg.hazard_l_r * h.f)
            if cfg.circulation is Circulation.GOAL_DIRECTED:
                px -= gx
                py -= gy
                if self._side is None:
                    self._side = h.side
                continue
            # FIXED: radial push (-grad) and a tangential part rotated by +90 deg * side
            k = cfg.circulation_gain * h.side
            vx += -gx + k * gy
            vy += -gy - k * gx
        if self._side is not None and (px or py):
            # one circulation for the summed push: two parts of a region seen as two hazards
            # must not turn the rover opposite ways (their tangents would cancel: a stall)
            self._side = goal_side(px, py, *to_goal, self._side)
            k = cfg.circulation_gain * self._side * circulation_weight(px, py, *to_goal)
            vx += px - k * py
            vy += py + k * px
        return vx, vy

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
        self._update_hazards(x_m, y_m, psi_rad, z_t1_hat, detected)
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
        hx, hy = self._hazard_field(x_m, y_m, detected)
        if cfg.goal_capture_radius_m > 0.0 and dist < 2.0 * cfg.goal_capture_radius_m:
            sight = line_of_sight_weight(x_m, y_m, cfg.goal_x_m, cfg.goal_y_m,
                                         self.hazard_points())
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
