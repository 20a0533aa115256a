"""The run as a 3D scene: what the marker node publishes as visualization_msgs/MarkerArray.

Pure core (no rclpy): plain dataclasses; :mod:`rover_bringup.markers_node` turns them into
messages. Four scenes (topics), each a complete state (a DELETEALL first, then every marker),
so that any single message -- live or at a seek in a bag -- shows the whole picture:

* ``map``        the scenario: true obstacles (grey cylinders), rough regions of eq. (44)
                 (brown discs of radius ``radius_m``), start (blue) and goal (green) with the
                 goal tolerance as a ring;
* ``landmarks``  the EKF-SLAM map (eqs. 37-43): estimated landmark positions (orange spheres)
                 and their position covariance ellipses at ``ellipse_probability`` (ours 0.95);
* ``hazards``    detected rough terrain: a red sphere where each detection episode started
                 (the SLAM pose when ẑ_t1 first crossed the threshold) and the stretches of the
                 driven path during which it was detected (red);
* ``path``       the driven path: SLAM estimate (blue) and ground truth (white), one point per
                 ``path_spacing_m`` (ours), and the current SLAM pose (arrow).

The scene is published every ``publish_period_s`` of simulated time (ours), at the first step
whose stamp reaches the next publication time, so a lockstep run gives the same markers every
time. Everything is in the ``map`` frame, in metres.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field
from typing import Sequence

from rover_common import graph

__all__ = [
    'Color', 'Marker', 'MarkerConfig', 'MarkerScene', 'SCENES', 'VIZ_TOPICS', 'covariance_ellipse',
    'ellipse_scale',
]

SCENES = ('map', 'landmarks', 'hazards', 'path')
VIZ_KEYS = {scene: f'viz_{scene}' for scene in SCENES}  # scene -> its graph-table topic key
# Default-namespace name -> type of each scene's topic (the graph table's viz_* topics).
VIZ_TOPICS = {graph.default_name(k): graph.topic(k).type for k in VIZ_KEYS.values()}

# Marker type and action codes of visualization_msgs/Marker.
ARROW, CUBE, SPHERE, CYLINDER, LINE_STRIP, LINE_LIST = 0, 1, 2, 3, 4, 5
ADD, DELETEALL = 0, 3

Point = tuple[float, float]


@dataclass(frozen=True)
class Color:
    """An RGBA colour, components in [0, 1]."""

    r: float
    g: float
    b: float
    a: float = 1.0


GREY = Color(0.6, 0.6, 0.6)
BROWN = Color(0.55, 0.35, 0.15, 0.45)
GREEN = Color(0.1, 0.8, 0.2)
BLUE = Color(0.2, 0.4, 1.0)
ORANGE = Color(1.0, 0.6, 0.0)
RED = Color(1.0, 0.1, 0.1)
WHITE = Color(0.95, 0.95, 0.95, 0.8)


@dataclass(frozen=True, kw_only=True)
class Marker:
    """One visualization_msgs/Marker in the map frame (z = 0 plane, SI units)."""

    ns: str
    id: int
    type: int
    action: int = ADD
    x_m: float = 0.0
    y_m: float = 0.0
    z_m: float = 0.0
    yaw_rad: float = 0.0
    scale: tuple[float, float, float] = (1.0, 1.0, 1.0)
    color: Color = GREY
    points: tuple[tuple[float, float, float], ...] = ()
    text: str = ''


@dataclass(frozen=True, kw_only=True)
class MarkerConfig:
    """What the scenes draw and how often (ours)."""

    publish_period_s: float = 1.0       # ours: simulated time between two scenes
    path_spacing_m: float = 0.05        # ours: a path point at least this far from the last
    ellipse_probability: float = 0.95   # ours: probability mass inside a covariance ellipse
    ellipse_points: int = 48            # ours: vertices of an ellipse line strip
    goal_tolerance_m: float = 0.1       # drawn as a ring around the goal

    def __post_init__(self) -> None:
        for name in ('publish_period_s', 'path_spacing_m', 'goal_tolerance_m'):
            v = getattr(self, name)
            if not (math.isfinite(v) and v > 0.0):
                raise ValueError(f'{name} must be a finite number > 0, got {v!r}')
        if not 0.0 < self.ellipse_probability < 1.0:
            raise ValueError(
                f'ellipse_probability must be in (0, 1), got {self.ellipse_probability!r}'
            )
        if self.ellipse_points < 8:
            raise ValueError(f'ellipse_points must be >= 8, got {self.ellipse_points!r}')


def ellipse_scale(probability: float) -> float:
    """Return the ellipse scale k for a probability (chi-square, 2 dof).

    K such that the ellipse (p-m)ᵀ C⁻¹ (p-m) = k² holds ``probability`` of a 2-D Gaussian:
    the chi-square (2 dof) quantile, k² = −2 ln(1 − p) (k ≈ 2.4477 at p = 0.95).
    """
    return math.sqrt(-2.0 * math.log1p(-probability))


def covariance_ellipse(mean: Point, cov: Sequence[Sequence[float]], *, probability: float = 0.95,
                       n: int = 48) -> list[Point]:
    """Return the probability ellipse of a 2x2 covariance as a closed polygon.

    Closed polygon (n + 1 points, last = first) of the ``probability`` ellipse of a 2x2
    covariance: semi-axes k·√λ₁, k·√λ₂ along the eigenvectors (closed-form 2x2 eigen).
    """
    a, b, c = float(cov[0][0]), 0.5 * (float(cov[0][1]) + float(cov[1][0])), float(cov[1][1])
    if not all(math.isfinite(v) for v in (a, b, c)):
        raise ValueError(f'covariance is not finite: {cov!r}')
    half_trace, det = 0.5 * (a + c), a * c - b * b
    disc = math.sqrt(max(0.0, half_trace * half_trace - det))
    l1, l2 = half_trace + disc, half_trace - disc
    if l2 < -1e-12 * max(1.0, abs(l1)):
        raise ValueError(f'covariance is not positive semi-definite: {cov!r}')
    theta = 0.5 * math.atan2(2.0 * b, a - c)  # direction of the major axis
    k = ellipse_scale(probability)
    r1, r2 = k * math.sqrt(max(l1, 0.0)), k * math.sqrt(max(l2, 0.0))
    ct, st = math.cos(theta), math.sin(theta)
    out = []
    for i in range(n + 1):
        phi = 2.0 * math.pi * (i % n) / n
        u, v = r1 * math.cos(phi), r2 * math.sin(phi)
        out.append((mean[0] + ct * u - st * v, mean[1] + st * u + ct * v))
    return out


@dataclass
class _Path:
    spacing_m: float
    points: list[Point] = field(default_factory=list)

    def add(self, p: Point) -> bool:
        """Append ``p`` if it is ``spacing_m`` from the last point; True if appended."""
        if not self.points or math.hypot(p[0] - self.points[-1][0], p[1] - self.points[-1][1]) \
                >= self.spacing_m:
            self.points.append(p)
            return True
        return False


def _pts(points: Sequence[Point], z_m: float = 0.0) -> tuple[tuple[float, float, float], ...]:
    return tuple((float(x), float(y), z_m) for x, y in points)


class MarkerScene:
    """Accumulates the run step by step; :meth:`step` returns the scenes when one is due."""

    def __init__(self, config: MarkerConfig, *, landmarks_true: Sequence[Point] = (),
                 rough_regions: Sequence[tuple[float, float, float]] = (),
                 start: Point | None = None, goal: Point | None = None) -> None:
        self.config = config
        self.landmarks_true = [tuple(map(float, p)) for p in landmarks_true]
        self.rough_regions = [tuple(map(float, r)) for r in rough_regions]  # (x, y, radius)
        self.start, self.goal = start, goal
        self.est_path = _Path(config.path_spacing_m)
        self.true_path = _Path(config.path_spacing_m)
        self.hazard_onsets: list[Point] = []
        self.hazard_segments: list[list[Point]] = []  # path points while detected
        self._hazard_tails: list[Point] = []  # the last detected pose of each segment
        self.external_hazards: list[Point] | None = None  # /guidance/hazards, when published
        self._detected = False
        self._next_publish_ns: int | None = None
        self.pose: tuple[float, float, float] | None = None
        self.landmarks: list[Point] = []
        self.landmark_covs: list[tuple[tuple[float, float], tuple[float, float]]] | None = None

    def step(self, t_ns: int, *, slam_pose: tuple[float, float, float], detected: bool,
             landmarks: Sequence[Point],
             landmark_covs: Sequence[Sequence[Sequence[float]]] | None = None,
             true_pose: Point | None = None) -> dict[str, list[Marker]] | None:
        """Take one step's inputs; the scenes when they are due.

        Take step ``t_ns``'s SLAM pose, detection flag, mapped landmarks (and their 2x2
        covariances if known); returns {scene: markers} when a scene is due, else None.
        """
        x, y, psi = slam_pose
        self.pose = (float(x), float(y), float(psi))
        moved = self.est_path.add((x, y))
        if true_pose is not None:
            self.true_path.add(true_pose)
        if detected and not self._detected:
            self.hazard_onsets.append((x, y))
            self.hazard_segments.append([(x, y)])
            self._hazard_tails.append((x, y))
        elif detected:
            if moved:
                self.hazard_segments[-1].append((x, y))
            self._hazard_tails[-1] = (x, y)
        self._detected = detected
        self.landmarks = [(float(p[0]), float(p[1])) for p in landmarks]
        self.landmark_covs = None if landmark_covs is None else [
            ((float(c[0][0]), float(c[0][1])), (float(c[1][0]), float(c[1][1])))
            for c in landmark_covs]
        period_ns = int(round(self.config.publish_period_s * 1e9))
        if self._next_publish_ns is None:
            self._next_publish_ns = t_ns
        if t_ns < self._next_publish_ns:
            return None
        while self._next_publish_ns <= t_ns:
            self._next_publish_ns += period_ns
        return self.scenes()

    # -- scenes -------------------------------------------------------------------------
    def scenes(self) -> dict[str, list[Marker]]:
        """Every scene's markers, by scene name."""
        return {'map': self.map_markers(), 'landmarks': self.landmark_markers(),
                'hazards': self.hazard_markers(), 'path': self.path_markers()}

    @staticmethod
    def _clear(ns: str) -> Marker:
        return Marker(ns=ns, id=0, type=ARROW, action=DELETEALL)

    def map_markers(self) -> list[Marker]:
        """Return the scenario scene: obstacles, rough regions, start, goal."""
        out = [self._clear('map')]
        for i, (x, y) in enumerate(self.landmarks_true):
            out.append(Marker(ns='map/obstacles', id=i, type=CYLINDER, x_m=x, y_m=y, z_m=0.05,
                              scale=(0.08, 0.08, 0.1), color=GREY))
        for i, (x, y, r) in enumerate(self.rough_regions):
            out.append(Marker(ns='map/rough_regions', id=i, type=CYLINDER, x_m=x, y_m=y,
                              z_m=-0.005, scale=(2 * r, 2 * r, 0.01), color=BROWN))
        if self.start is not None:
            out.append(Marker(ns='map/start', id=0, type=SPHERE, x_m=self.start[0],
                              y_m=self.start[1], scale=(0.08, 0.08, 0.08), color=BLUE))
        if self.goal is not None:
            out.append(Marker(ns='map/goal', id=0, type=SPHERE, x_m=self.goal[0], y_m=self.goal[1],
                              scale=(0.08, 0.08, 0.08), color=GREEN))
            tol2 = self.config.goal_tolerance_m ** 2
            ring = covariance_ellipse(self.goal, ((tol2, 0.0), (0.0, tol2)),  # k = 1: a circle
                                      probability=-math.expm1(-0.5), n=self.config.ellipse_points)
            out.append(Marker(ns='map/goal_tolerance', id=0, type=LINE_STRIP,
                              scale=(0.01, 0.0, 0.0), color=GREEN, points=_pts(ring)))
        return out

    def landmark_markers(self) -> list[Marker]:
        """Return the SLAM map scene: landmark spheres and their ellipses."""
        out = [self._clear('landmarks')]
        for i, (x, y) in enumerate(self.landmarks):
            out.append(Marker(ns='landmarks/estimate', id=i, type=SPHERE, x_m=x, y_m=y, z_m=0.05,
                              scale=(0.05, 0.05, 0.05), color=ORANGE))
            if self.landmark_covs is not None and i < len(self.landmark_covs):
                ring = covariance_ellipse((x, y), self.landmark_covs[i],
                                          probability=self.config.ellipse_probability,
                                          n=self.config.ellipse_points)
                out.append(Marker(ns='landmarks/covariance', id=i, type=LINE_STRIP,
                                  scale=(0.01, 0.0, 0.0), color=ORANGE, points=_pts(ring, 0.05)))
        return out

    def hazard_markers(self) -> list[Marker]:
        """Return the hazards scene: detection onsets and the detected stretches of path."""
        out = [self._clear('hazards')]
        onsets = self.hazard_onsets if self.external_hazards is None else self.external_hazards
        for i, (x, y) in enumerate(onsets):
            out.append(Marker(ns='hazards/detected', id=i, type=SPHERE, x_m=x, y_m=y, z_m=0.02,
                              scale=(0.12, 0.12, 0.12), color=Color(1.0, 0.1, 0.1, 0.8)))
        for i, (points, tail) in enumerate(zip(self.hazard_segments, self._hazard_tails)):
            seg = points if points[-1] == tail else points + [tail]
            if len(seg) >= 2:
                out.append(Marker(ns='hazards/detected_path', id=i, type=LINE_STRIP,
                                  scale=(0.03, 0.0, 0.0), color=RED, points=_pts(seg, 0.01)))
        return out

    def path_markers(self) -> list[Marker]:
        """Return the path scene: SLAM and true paths and the current pose."""
        out = [self._clear('path')]
        if len(self.est_path.points) >= 2:
            out.append(Marker(ns='path/slam', id=0, type=LINE_STRIP, scale=(0.015, 0.0, 0.0),
                              color=BLUE, points=_pts(self.est_path.points)))
        if len(self.true_path.points) >= 2:
            out.append(Marker(ns='path/truth', id=0, type=LINE_STRIP, scale=(0.01, 0.0, 0.0),
                              color=WHITE, points=_pts(self.true_path.points)))
        if self.pose is not None:
            x, y, psi = self.pose
            out.append(Marker(ns='path/rover', id=0, type=ARROW, x_m=x, y_m=y, yaw_rad=psi,
                              scale=(0.2, 0.05, 0.05), color=BLUE))
        return out
