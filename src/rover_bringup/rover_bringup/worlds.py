"""Random worlds like the paper's, for campaigns (pure core: no rclpy).

A world is a :class:`rover_common.scenario.Scenario`, written as a scenario YAML so that
any run of a campaign re-runs with the headless runner or the graph. World ``i`` of a
campaign with seed ``S`` is drawn from ``numpy.random.default_rng([S, i])`` alone, so the
worlds do not depend on how many are drawn, in which order, or on which worker.

Ranges (all ours; "along" and "across" are relative to the straight start->goal line of
length D):

================  =============================  =============================
item              ``standard``                   ``hard``
================  =============================  =============================
start->goal D     4.5-9 m                        3-10 m
rough discs       1-3                            0-3
disc radius       0.3-0.9 m                      0.3-1.0 m
disc C_c / L_c    1.2-2.5 / 40                   1.2-2.5 / 40
disc centre       along 1.2..D-1.0 m, across     same
                  within +-(0.6 * radius)
disc by the goal  probability 0.3: one disc      same
                  1.0-1.6 m before the goal
landmarks         3-9                            3-12
landmark place    along -1..D+1 m, across        same
                  0.6-2.5 m either side
start heading     0.3: on the goal line; else    same
                  uniform +-90 deg off it
================  =============================  =============================

Two more profiles (issue 17; ours), worlds a user will meet:

================  =============================  =============================
item              ``long``                       ``goalside``
================  =============================  =============================
start->goal D     12-20 m                        4.5-9 m
rough discs       0-3, radius 0.3-0.9 m, along   one disc (radius 0.3-0.8 m) whose
                  1.2..D-1.0 m, across within    edge is 0.3-0.7 m before the goal,
                  +-(0.6 * radius)               across within +-radius; with
                                                 probability 0.25 instead two such
                                                 discs at +-(40-90) deg off the
                                                 line (one each side of the goal);
                                                 0.5: one more disc on the way
                                                 (along 1.2..D-2.5 m)
disc C_c / L_c    1.2-2.5 / 40                   1.2-2.5 / 40
landmarks         4-10, along the route only:    3-9, along -1..D+1 m
                  along -1 m .. reach, reach =
                  D * U(0.6, 1.0) (often none
                  within sensor range of the
                  last metres)
landmark across   0.6-2.5 m either side          0.6-2.5 m either side
start heading     as ``standard``                as ``standard``
================  =============================  =============================

:func:`goalside_grid` is a fixed grid of 63 such worlds (issue 17's test worlds): radius
0.3/0.55/0.8 m, edge 0.3/0.5/0.7 m before the goal, on the line or off it by 0.5 or 1
radius either side, and two discs one each side of the goal (90 deg) or at 60 deg.

Every world also keeps (ours): the start and the goal at least 0.3 m outside every disc;
discs at least 0.3 m apart (edge to edge); the start drawn uniformly in [0, 10] x [0, 10] m
and the goal line in any direction. The duration is ``120 + 60 * D`` s.
"""
from __future__ import annotations

import math
from pathlib import Path
from typing import Any, Final

import numpy as np

from rover_bag import strict_yaml
from rover_common.scenario import RegionSpec, Scenario, load_scenario

PROFILES: Final[tuple[str, ...]] = ('standard', 'hard', 'long', 'goalside')
CLEARANCE_M: Final[float] = 0.3      # ours: start/goal outside every disc, and disc gaps
SHARPNESS_L_C: Final[float] = 40.0   # paper Table II
_RANGES: Final[dict[str, dict[str, tuple[float, float]]]] = {
    'standard': {'distance': (4.5, 9.0), 'discs': (1, 3), 'radius': (0.3, 0.9),
                 'landmarks': (3, 9)},
    'hard': {'distance': (3.0, 10.0), 'discs': (0, 3), 'radius': (0.3, 1.0),
             'landmarks': (3, 12)},
    'long': {'distance': (12.0, 20.0), 'discs': (0, 3), 'radius': (0.3, 0.9),
             'landmarks': (4, 10), 'landmark_reach': (0.6, 1.0)},
    'goalside': {'distance': (4.5, 9.0), 'radius': (0.3, 0.8), 'gap': (0.3, 0.7),
                 'landmarks': (3, 9)},
}


class WorldError(ValueError):
    """A world cannot be generated or written."""


def profile_for(index: int, worlds: str) -> str:
    """Return the range of world ``index``: standard, hard, or alternating (mixed)."""
    if worlds == 'mixed':
        return PROFILES[index % 2]   # standard and hard, as before the new profiles
    if worlds not in PROFILES:
        raise WorldError(f"worlds must be one of {PROFILES + ('mixed',)}, got {worlds!r}")
    return worlds


def _outside(x: float, y: float, regions: list[RegionSpec]) -> bool:
    return all(math.hypot(x - r.x_m, y - r.y_m) >= r.radius_m + CLEARANCE_M for r in regions)


def generate_world(seed: int, index: int, profile: str) -> Scenario:
    """World ``index`` of campaign ``seed`` in range ``profile`` (deterministic)."""
    if profile not in PROFILES:
        raise WorldError(f'profile must be one of {PROFILES}, got {profile!r}')
    rng = np.random.default_rng([int(seed), int(index)])
    if profile == 'long':
        return _long_world(rng, seed, index)
    if profile == 'goalside':
        return _goalside_world(rng, seed, index)
    rg = _RANGES[profile]
    for _attempt in range(200):
        d = float(rng.uniform(*rg['distance']))
        sx, sy = (float(v) for v in rng.uniform(0.0, 10.0, 2))
        line = float(rng.uniform(-math.pi, math.pi))
        ux, uy = math.cos(line), math.sin(line)
        nx, ny = -uy, ux
        gx, gy = sx + d * ux, sy + d * uy

        def at(along: float, across: float) -> tuple[float, float]:
            return sx + along * ux + across * nx, sy + along * uy + across * ny

        regions: list[RegionSpec] = []
        n_discs = int(rng.integers(rg['discs'][0], rg['discs'][1] + 1))
        near_goal = n_discs > 0 and rng.uniform() < 0.3
        for j in range(n_discs):
            r = float(rng.uniform(*rg['radius']))
            if near_goal and j == 0:
                along = d - float(rng.uniform(1.0, 1.6))
            else:
                along = float(rng.uniform(1.2, max(1.2, d - 1.0)))
            across = float(rng.uniform(-0.6, 0.6)) * r
            cx, cy = at(along, across)
            cand = RegionSpec(x_m=cx, y_m=cy, radius_m=r,
                              strength_c_c=float(rng.uniform(1.2, 2.5)),
                              sharpness_l_c=SHARPNESS_L_C)
            if all(math.hypot(cx - q.x_m, cy - q.y_m) >= r + q.radius_m + CLEARANCE_M
                   for q in regions):
                regions.append(cand)
        if not (_outside(sx, sy, regions) and _outside(gx, gy, regions)):
            continue
        n_lm = int(rng.integers(rg['landmarks'][0], rg['landmarks'][1] + 1))
        landmarks = []
        for _ in range(n_lm):
            along = float(rng.uniform(-1.0, d + 1.0))
            across = float(rng.uniform(0.6, 2.5)) * (1.0 if rng.uniform() < 0.5 else -1.0)
            landmarks.append(tuple(round(v, 4) for v in at(along, across)))
        off = 0.0 if rng.uniform() < 0.3 else float(rng.uniform(-0.5 * math.pi, 0.5 * math.pi))
        psi0 = math.remainder(line + off, 2.0 * math.pi)
        return _scenario(profile, seed, index, rng, (sx, sy, psi0), (gx, gy), d, regions,
                         landmarks)
    raise WorldError(f'no valid world after 200 draws (seed {seed}, index {index})')


def _scenario(profile: str, seed: int, index: int, rng: np.random.Generator,
              start: tuple[float, float, float], goal: tuple[float, float], d: float,
              regions: list[RegionSpec], landmarks: list) -> Scenario:
    """Return the drawn world as a Scenario, rounded as its file writes it (120 + 60 D s)."""
    return Scenario(
        name=f'{profile}-{seed}-{index}', seed=int(rng.integers(0, 2 ** 31 - 1)),
        start=(round(start[0], 4), round(start[1], 4), round(start[2], 6)),
        goal=(round(goal[0], 4), round(goal[1], 4)),
        duration_s=round(120.0 + 60.0 * d, 1),
        rough_regions=tuple(RegionSpec(x_m=round(r.x_m, 4), y_m=round(r.y_m, 4),
                                       radius_m=round(r.radius_m, 4),
                                       strength_c_c=round(r.strength_c_c, 4),
                                       sharpness_l_c=r.sharpness_l_c) for r in regions),
        landmarks=tuple(landmarks))  # type: ignore[arg-type]


def _frame(rng: np.random.Generator, d: float) -> tuple[Any, tuple[float, float],
                                                        tuple[float, float], float]:
    """Start uniform in [0, 10]^2 m, goal line in any direction: (at, start, goal, line)."""
    sx, sy = (float(v) for v in rng.uniform(0.0, 10.0, 2))
    line = float(rng.uniform(-math.pi, math.pi))
    ux, uy = math.cos(line), math.sin(line)

    def at(along: float, across: float) -> tuple[float, float]:
        return sx + along * ux - across * uy, sy + along * uy + across * ux
    return at, (sx, sy), (sx + d * ux, sy + d * uy), line


def _start_heading(rng: np.random.Generator, line: float) -> float:
    off = 0.0 if rng.uniform() < 0.3 else float(rng.uniform(-0.5 * math.pi, 0.5 * math.pi))
    return math.remainder(line + off, 2.0 * math.pi)


def _long_world(rng: np.random.Generator, seed: int, index: int) -> Scenario:
    """``long``: 12-20 m, 4-10 landmarks along the route up to a fraction of it, 0-3 discs."""
    rg = _RANGES['long']
    for _attempt in range(200):
        d = float(rng.uniform(*rg['distance']))
        at, (sx, sy), (gx, gy), line = _frame(rng, d)
        regions: list[RegionSpec] = []
        for _ in range(int(rng.integers(rg['discs'][0], rg['discs'][1] + 1))):
            r = float(rng.uniform(*rg['radius']))
            cx, cy = at(float(rng.uniform(1.2, d - 1.0)), float(rng.uniform(-0.6, 0.6)) * r)
            if all(math.hypot(cx - q.x_m, cy - q.y_m) >= r + q.radius_m + CLEARANCE_M
                   for q in regions):
                regions.append(RegionSpec(x_m=cx, y_m=cy, radius_m=r,
                                          strength_c_c=float(rng.uniform(1.2, 2.5)),
                                          sharpness_l_c=SHARPNESS_L_C))
        if not (_outside(sx, sy, regions) and _outside(gx, gy, regions)):
            continue
        reach = d * float(rng.uniform(*rg['landmark_reach']))
        landmarks = []
        for _ in range(int(rng.integers(rg['landmarks'][0], rg['landmarks'][1] + 1))):
            along = float(rng.uniform(-1.0, reach))
            across = float(rng.uniform(0.6, 2.5)) * (1.0 if rng.uniform() < 0.5 else -1.0)
            landmarks.append(tuple(round(v, 4) for v in at(along, across)))
        return _scenario('long', seed, index, rng, (sx, sy, _start_heading(rng, line)),
                         (gx, gy), d, regions, landmarks)
    raise WorldError(f'no valid world after 200 draws (seed {seed}, index {index})')


def _goalside_world(rng: np.random.Generator, seed: int, index: int) -> Scenario:
    """``goalside``: one disc whose edge is 0.3-0.7 m before the goal (and sometimes a pair)."""
    rg = _RANGES['goalside']
    for _attempt in range(200):
        d = float(rng.uniform(*rg['distance']))
        at, (sx, sy), (gx, gy), line = _frame(rng, d)
        r = float(rng.uniform(*rg['radius']))
        gap = float(rng.uniform(*rg['gap']))
        c = r + gap
        if rng.uniform() < 0.25:   # two discs, one each side of the goal line
            a = float(rng.uniform(math.radians(40.0), math.radians(90.0)))
            centres = [at(d - c * math.cos(a), c * math.sin(a)),
                       at(d - c * math.cos(a), -c * math.sin(a))]
        else:
            across = float(rng.uniform(-1.0, 1.0)) * r
            centres = [at(d - math.sqrt(c * c - across * across), across)]
        regions = [RegionSpec(x_m=cx, y_m=cy, radius_m=r,
                              strength_c_c=float(rng.uniform(1.2, 2.5)),
                              sharpness_l_c=SHARPNESS_L_C) for cx, cy in centres]
        if rng.uniform() < 0.5:   # and another disc on the way
            r2 = float(rng.uniform(*rg['radius']))
            cx, cy = at(float(rng.uniform(1.2, max(1.2, d - 2.5))),
                        float(rng.uniform(-0.6, 0.6)) * r2)
            if all(math.hypot(cx - q.x_m, cy - q.y_m) >= r2 + q.radius_m + CLEARANCE_M
                   for q in regions):
                regions.append(RegionSpec(x_m=cx, y_m=cy, radius_m=r2,
                                          strength_c_c=float(rng.uniform(1.2, 2.5)),
                                          sharpness_l_c=SHARPNESS_L_C))
        if not (_outside(sx, sy, regions) and _outside(gx, gy, regions)):
            continue
        landmarks = []
        for _ in range(int(rng.integers(rg['landmarks'][0], rg['landmarks'][1] + 1))):
            along = float(rng.uniform(-1.0, d + 1.0))
            across = float(rng.uniform(0.6, 2.5)) * (1.0 if rng.uniform() < 0.5 else -1.0)
            landmarks.append(tuple(round(v, 4) for v in at(along, across)))
        return _scenario('goalside', seed, index, rng, (sx, sy, _start_heading(rng, line)),
                         (gx, gy), d, regions, landmarks)
    raise WorldError(f'no valid world after 200 draws (seed {seed}, index {index})')


GOALSIDE_RADII_M: Final[tuple[float, ...]] = (0.3, 0.55, 0.8)
GOALSIDE_GAPS_M: Final[tuple[float, ...]] = (0.3, 0.5, 0.7)
GOALSIDE_OFFSETS: Final[tuple[float, ...]] = (0.0, 0.5, 1.0, -0.5, -1.0)  # x radius, across
GOALSIDE_PAIR_DEG: Final[tuple[float, ...]] = (90.0, 60.0)  # two discs: bearing off the line


def _goalside_landmarks(d: float) -> tuple[tuple[float, float], ...]:
    """Landmarks of the grid worlds: every 1.5 m along the route, 1.5 m either side."""
    out = []
    along = 0.5
    side = 1.0
    while along <= d + 0.8:
        out.append((round(1.0 + along, 4), round(3.0 + 1.5 * side, 4)))
        along += 1.5
        side = -side
    return tuple(out)


def goalside_grid() -> list[Scenario]:
    """Return the fixed grid of hazard-by-the-goal worlds (issue 17), deterministic.

    Start (1, 3) facing the goal (6, 3) (D = 5 m). One disc of radius r in
    :data:`GOALSIDE_RADII_M` whose edge is g in :data:`GOALSIDE_GAPS_M` before the goal, its
    centre r + g from the goal and o * r across the line (o in :data:`GOALSIDE_OFFSETS`); and
    two discs of radius r with edges g from the goal, at +-a off the line behind the goal's
    approach (a in :data:`GOALSIDE_PAIR_DEG`; 90 deg: one each side of the goal), C_c 2.0.
    World i has seed i + 1: independent noise, so the grid's SLAM figures are 63 draws.
    """
    sx, sy, gx, gy = 1.0, 3.0, 6.0, 3.0
    d = gx - sx
    lms = _goalside_landmarks(d)
    out: list[Scenario] = []

    def disc(cx: float, cy: float, r: float) -> RegionSpec:
        return RegionSpec(x_m=round(cx, 4), y_m=round(cy, 4), radius_m=r, strength_c_c=2.0,
                          sharpness_l_c=SHARPNESS_L_C)

    for r in GOALSIDE_RADII_M:
        for g in GOALSIDE_GAPS_M:
            c = r + g   # centre to goal
            for o in GOALSIDE_OFFSETS:
                across = o * r
                along = math.sqrt(c * c - across * across)
                out.append(Scenario(
                    name=f'goalside-r{r:g}-g{g:g}-o{o:+g}', seed=len(out) + 1,
                    start=(sx, sy, 0.0), goal=(gx, gy), duration_s=round(120.0 + 60.0 * d, 1),
                    rough_regions=(disc(gx - along, gy + across, r),), landmarks=lms))
            for a in GOALSIDE_PAIR_DEG:
                t = math.radians(a)
                out.append(Scenario(
                    name=f'goalside-pair-r{r:g}-g{g:g}-a{a:g}', seed=len(out) + 1,
                    start=(sx, sy, 0.0), goal=(gx, gy), duration_s=round(120.0 + 60.0 * d, 1),
                    rough_regions=(disc(gx - c * math.cos(t), gy + c * math.sin(t), r),
                                   disc(gx - c * math.cos(t), gy - c * math.sin(t), r)),
                    landmarks=lms))
    return out


def scenario_to_mapping(s: Scenario) -> dict:
    """Return the ``scenario:`` document of a file (inverse of ``scenario_from_mapping``)."""
    return {'scenario': {
        'name': s.name, 'seed': s.seed, 'start': list(s.start), 'goal': list(s.goal),
        'duration_s': s.duration_s,
        'rough_regions': [{'x_m': r.x_m, 'y_m': r.y_m, 'radius_m': r.radius_m,
                           'strength_c_c': r.strength_c_c, 'sharpness_l_c': r.sharpness_l_c}
                          for r in s.rough_regions],
        'landmarks': [list(lm) for lm in s.landmarks]}}


def write_scenario(s: Scenario, path: str | Path) -> Path:
    """Write ``s`` as a scenario YAML that :func:`load_scenario` reads back to ``s``."""
    p = Path(path)
    try:
        p.parent.mkdir(parents=True, exist_ok=True)
        p.write_text(f'# generated world {s.name} (rover_bringup.worlds)\n'
                     + strict_yaml.dump(scenario_to_mapping(s), sort_keys=False))
    except OSError as exc:
        raise WorldError(f'cannot write scenario {p}: {exc.strerror}') from exc
    if load_scenario(p) != s:
        raise WorldError(f'scenario {p} does not read back to the generated world')
    return p
