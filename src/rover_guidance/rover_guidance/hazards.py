"""Hazard memory and circulation (ours, around the paper's eqs. 32-36).

Pure: no rclpy. :class:`HazardMemory` remembers where the rough terrain was detected (one
centre per detection, or regions of points along the detected track, ``AvoidanceMode``) and
gives the hazard field, minus the gradient of eq. (35), with the circulation term that turns
the rover around a hazard instead of into a stall. The forms and why are in docs/design.md.
"""
from __future__ import annotations

import math
from collections import deque
from dataclasses import dataclass, field
from typing import NamedTuple, Sequence

from rover_guidance.config import AvoidanceMode, Circulation, GuidanceConfig
from rover_guidance.fields import (moving_centre_origin_free, moving_centre_paper,
                                   repulsive_gradient, sigmoid_gain)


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
    flips: int = 0   # GOAL_DIRECTED: side flips made while this hazard pushed hardest


ENTRY_MIN_M = 0.06   # ours: REGION: shorter moves before an onset do not tell the entry direction


class HazardMemory:
    """The remembered hazards and their field (eqs. 32-36 and ours), per guidance step.

    ``config`` is read on every step (a live reconfiguration takes effect at once), except
    for the episode gap and the track length, fixed at construction.
    """

    def __init__(self, *, config: GuidanceConfig) -> None:
        self.config = config
        self.hazards: list[Hazard] = []
        self._was_detected = False
        self._ever_detected = False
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
        # REGION: (i, j) -> (points of i and j seen, their least distance) for the clusters
        self._pair_gap_m: dict[tuple[int, int], tuple[int, int, float]] = {}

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

    # -- the moving repulsive potential ------------------------------------------------
    def update_hazards(self, x: float, y: float, psi: float, z_t1_hat: float,
                       detected: bool) -> None:
        """Remember this step's detection at the estimated pose (eqs. 32-34 and ours)."""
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

    def pair_gap_m(self, i: int, j: int) -> float:
        """REGION: least distance between the points of hazards ``i`` and ``j`` [m].

        Cached; a hazard's points are only ever appended, so only new points are compared.
        """
        i, j = min(i, j), max(i, j)
        a, b = self.hazards[i].points, self.hazards[j].points
        na, nb, d = self._pair_gap_m.get((i, j), (0, 0, math.inf))
        if (na, nb) != (len(a), len(b)):
            for p, qs in [(p, b) for p in a[na:]] + [(q, a[:na]) for q in b[nb:]]:
                for q in qs:
                    d = min(d, math.hypot(p.x_m - q.x_m, p.y_m - q.y_m))
            self._pair_gap_m[(i, j)] = (len(a), len(b), d)
        return d

    def _linked(self, i: int, j: int) -> bool:
        """Whether hazards i and j come within ``circulation_cluster_gap_m`` (see cluster)."""
        gap = self.config.circulation_cluster_gap_m
        if gap <= 0.0 or i == j:
            return False
        if self.config.mode is AvoidanceMode.REGION:
            return self.pair_gap_m(i, j) <= gap
        (ax, ay), (bx, by) = self.hazards[i].centre, self.hazards[j].centre
        return math.hypot(ax - bx, ay - by) <= gap

    def cluster(self, index: int) -> list[int]:
        """Ours: the hazards that form one obstacle with hazard ``index`` (itself included).

        Hazards are linked when their remembered points (REGION; the centres in ORIGIN_FREE)
        come within ``circulation_cluster_gap_m`` of each other: the field of eq. (35) does
        not pass between them (docs/design.md), so for the circulation they are one obstacle.
        """
        out, todo = [index], [index]
        while todo:
            i = todo.pop()
            for j in range(len(self.hazards)):
                if j not in out and self._linked(i, j):
                    out.append(j)
                    todo.append(j)
        return sorted(out)

    def _side_may_flip(self, index: int) -> bool:
        """GOAL_DIRECTED: whether the side may flip while hazard ``index`` pushes hardest."""
        return self._obstacle_may_flip(self.cluster(index))

    def _obstacle_may_flip(self, members: list[int]) -> bool:
        """Whether the side may flip around the obstacle ``members`` (see :meth:`cluster`).

        Alone, always; one of an obstacle of several hazards, while the obstacle's hazards
        have made fewer than ``circulation_cluster_flips`` flips between them.
        """
        return (len(members) < 2 or sum(self.hazards[i].flips for i in members)
                < self.config.circulation_cluster_flips)

    def _backout_tangent_gain(self, index: int, x: float, y: float, bx: float, by: float,
                              to_goal: tuple[float, float]) -> float:
        """Ours (issue 17): the signed tangent/back-out ratio while hazard ``index`` is detected.

        While the goal-directed side is held by the cluster rule (``index`` is one of an
        obstacle of several hazards whose flips are spent), the back-out B gets the tangent
        of that side, ``k side (-B_y, B_x)`` with ``k = backout_circulation_gain (1 + cos
        phi) / 2`` (:func:`circulation_weight`), so the rover leaves the edge along it instead
        of reversing onto its own track (the edge-following stutter of goalside world 162 of
        seed 11), provided the resulting direction leads away from (or square to) every
        remembered point of the obstacle within ``circulation_cluster_gap_m`` of X: B is the
        reverse of the entry direction, the outward normal only for a head-on entry. 0
        elsewhere, and when the gain is 0 (the earlier back-out).
        """
        cfg = self.config
        if (cfg.backout_circulation_gain <= 0.0 or self._side is None
                or cfg.circulation is not Circulation.GOAL_DIRECTED):
            return 0.0
        members = self.cluster(index)
        if self._obstacle_may_flip(members):   # alone, or a flip still to spend
            return 0.0
        k = cfg.backout_circulation_gain * self._side * circulation_weight(bx, by, *to_goal)
        dx, dy = bx - k * by, by + k * bx
        reach = cfg.circulation_cluster_gap_m
        for i in members:
            for p in self.hazards[i].points:
                rx, ry = x - p.x_m, y - p.y_m
                if math.hypot(rx, ry) <= reach and dx * rx + dy * ry < 0.0:
                    return 0.0
        return k

    def hazard_field(self, x: float, y: float, detected: bool) -> tuple[float, float]:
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
        strongest, strongest_push = -1, 0.0   # GOAL_DIRECTED: the hazard pushing hardest
        for index, h in enumerate(self.hazards):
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
                    bx = -push * math.cos(self._episode_psi)
                    by = -push * math.sin(self._episode_psi)
                    k = self._backout_tangent_gain(index, x, y, bx, by, to_goal)
                    vx += bx - k * by
                    vy += by + k * bx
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
                if math.hypot(gx, gy) > strongest_push:
                    strongest, strongest_push = index, math.hypot(gx, gy)
                if self._side is None:
                    self._side = h.side
                continue
            # FIXED: radial push (-grad) and a tangential part rotated by +90 deg * side
            k = cfg.circulation_gain * h.side
            vx += -gx + k * gy
            vy += -gy - k * gx
        if self._side is not None and (px or py):
            # one circulation for the summed push: two parts of a region seen as two hazards
            # must not turn the rover opposite ways (their tangents would cancel: a stall).
            # Around hazards that form one obstacle (cluster) the side flips at most
            # circulation_cluster_flips times: flipping at each in turn swept the rover to and
            # fro in front of the gap between two discs (goalside world 162 of seed 11)
            if strongest < 0 or self._side_may_flip(strongest):
                side = goal_side(px, py, *to_goal, self._side)
                if side != self._side and strongest >= 0:
                    self.hazards[strongest].flips += 1
                self._side = side
            k = cfg.circulation_gain * self._side * circulation_weight(px, py, *to_goal)
            vx += px - k * py
            vy += py + k * px
        return vx, vy
