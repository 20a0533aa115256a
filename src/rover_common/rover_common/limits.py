"""The bounds a run must stay in (pure: no rclpy); all of them ours.

A value outside them is a configuration error (exit 2, one line) wherever it comes from: a
scenario file, a params file or ``--set``. They keep a run finite in time and memory (the
headless runner keeps one row per step) and the numbers physical for a 0.5 kg rover:

| bound | value |
|---|---|
| control period ``dt_s`` | 1 ms .. 1 s (the paper's is 0.09 s) |
| ``duration_s`` | > 0 and <= 3600 s |
| steps, ``duration_s / dt_s`` | <= 100 000 |
| landmarks | 1 .. 20 000 |
| rough regions | <= 1 000 |
| coordinates of start, goal, landmarks, regions | within +-1 000 m |
| start to goal | <= 500 m |
| rough-region radius | <= 100 m |
"""
from __future__ import annotations

import math
from typing import Iterable, Sequence

DT_MIN_S, DT_MAX_S = 1e-3, 1.0
MAX_DURATION_S = 3600.0
MAX_STEPS = 100_000
MAX_LANDMARKS = 20_000
MAX_REGIONS = 1_000
MAX_COORDINATE_M = 1_000.0
MAX_GOAL_DISTANCE_M = 500.0
MAX_REGION_RADIUS_M = 100.0


class LimitError(ValueError):
    """A value outside the run's bounds (one line)."""


def check_run_length(dt_s: float, duration_s: float) -> None:
    """Raise LimitError when the period or the duration (or their step count) is out of bounds."""
    if not DT_MIN_S <= dt_s <= DT_MAX_S:
        raise LimitError(f'dt_s must be in {DT_MIN_S:g}..{DT_MAX_S:g} s, got {dt_s:.6g}')
    if not 0.0 < duration_s <= MAX_DURATION_S:
        raise LimitError(f'duration_s must be in (0, {MAX_DURATION_S:g}] s, got '
                         f'{duration_s:.6g}')
    steps = duration_s / dt_s
    if steps > MAX_STEPS:
        raise LimitError(f'duration_s / dt_s = {steps:.0f} steps, more than {MAX_STEPS}')


def _coords_ok(values: Iterable[float]) -> bool:
    return all(abs(v) <= MAX_COORDINATE_M for v in values)


def check_world(start: Sequence[float], goal: Sequence[float],
                landmarks: Sequence[Sequence[float]],
                regions: Sequence[tuple[float, float, float]]) -> None:
    """Raise LimitError for too many landmarks or regions, or places out of bounds.

    ``regions`` are (x, y, radius) triples.
    """
    if len(landmarks) > MAX_LANDMARKS:
        raise LimitError(f'{len(landmarks)} landmarks, more than {MAX_LANDMARKS}')
    if len(regions) > MAX_REGIONS:
        raise LimitError(f'{len(regions)} rough regions, more than {MAX_REGIONS}')
    what = [('start', start[:2]), ('goal', goal[:2])]
    what += [('a landmark', lm) for lm in landmarks]
    what += [('a rough region', r[:2]) for r in regions]
    for label, xy in what:
        if not _coords_ok(xy):
            raise LimitError(f'{label} at ({xy[0]:.6g}, {xy[1]:.6g}) m is beyond '
                             f'+-{MAX_COORDINATE_M:g} m')
    d = math.hypot(goal[0] - start[0], goal[1] - start[1])
    if d > MAX_GOAL_DISTANCE_M:
        raise LimitError(f'the goal is {d:.6g} m from the start, more than '
                         f'{MAX_GOAL_DISTANCE_M:g} m')
    for r in regions:
        if r[2] > MAX_REGION_RADIUS_M:
            raise LimitError(f'a rough region of radius {r[2]:.6g} m, more than '
                             f'{MAX_REGION_RADIUS_M:g} m')
