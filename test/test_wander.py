"""Issue 17: a wander over fresh ground that never gets closer ends as no progress.

The no-progress rule (``rover_common.run_end``) counts a square not visited before as progress
only for ``PROGRESS_DETOUR_S`` after the distance to the goal last reached a new best. Hand-made
step sequences with hand-derived end steps, and goalside world 162 of seed 11 headless (the
wanderer between two discs by the goal that used to end by its duration).
"""
from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from rover_bringup.config import resolve_all
from rover_bringup.runner import run
from rover_common.run_end import (EXIT_CODES, PROGRESS_DETOUR_S, ProgressClock, RunEnd,
                                  longest_without_progress_s)

PARAMS = Path(__file__).resolve().parent.parent / 'src/rover_bringup/config/params.yaml'
DT = 0.09
NS = 10 ** 9


def _ns(k: int) -> int:
    return round(k * DT * NS)


def _run_end(path, goal=(0.0, 0.0), no_progress_s=10.0, duration_s=10_000.0):
    """Feed ``path(k) -> (x, y)`` to a RunEnd; return (the step it ends at, the end)."""
    end, k = RunEnd(duration_s, DT, no_progress_s=no_progress_s), 0
    while True:
        x, y = path(k)
        if end.update(_ns(k), False, math.hypot(x - goal[0], y - goal[1]),
                      position=(x, y)) is not None:
            return k, end
        k += 1


def test_the_detour_bound_is_ours_and_a_minute():
    assert PROGRESS_DETOUR_S == 60.0
    assert ProgressClock().detour_s == PROGRESS_DETOUR_S


def test_fresh_ground_counts_only_within_the_bound_after_the_best():
    """Straight away from the goal at 0.01 m per step: a new square every 25 steps, no best.

    x = 1.125 + 0.01 k crosses a multiple of 0.25 m between steps 12 and 13, 37 and 38, ...:
    squares are entered at k = 13 + 25 m. The best is step 0's; squares count while
    k DT < 60 s (k < 666.7): the last one counted is k = 663. With no_progress_s = 10 s the run
    ends at the first k with (k - 663) DT >= 10 s: k = 775 (69.75 s).
    """
    k, end = _run_end(lambda k: (1.125 + 0.01 * k, 0.0))
    assert end.kind == 'no_progress' and end.reason == 'no progress for 10 s'
    assert k == 775
    # the same walk, every square counted (no bound): never ends (checked over 2000 steps)
    clock = ProgressClock(detour_s=math.inf)
    assert max(clock.update(_ns(k), 1.125 + 0.01 * k, (1.125 + 0.01 * k, 0.0))
               for k in range(2000)) == pytest.approx(24 * DT)


def test_a_wander_around_the_goal_over_fresh_ground_ends_after_the_bound():
    """A circle of radius 2 m around the goal at 0.05 m/s: never closer, fresh squares.

    The lap takes 2 pi 2 / 0.05 = 251 s, so within the first 70 s every square is new; the best
    is step 0's. New squares count until 60 s; the last counted one comes at most one square's
    crossing (0.25 m diagonal: < 7.1 s) before: the run ends 10 s after it, in (63, 70] s.
    """
    w = 0.05 / 2.0   # rad/s
    k, end = _run_end(lambda k: (2.0 * math.cos(w * k * DT), 2.0 * math.sin(w * k * DT)))
    assert end.kind == 'no_progress'
    assert 60.0 + 10.0 - 7.1 < k * DT <= 60.0 + 10.0 + DT
    # before the bound (the old rule): fresh squares keep it going the whole lap
    clock = ProgressClock(detour_s=math.inf)
    worst = max(clock.update(_ns(k), 2.0, (2.0 * math.cos(w * k * DT),
                                           2.0 * math.sin(w * k * DT)))
                for k in range(round(240.0 / DT)))
    assert worst < 10.0


def test_a_back_and_forth_wander_drifting_onto_fresh_ground_ends():
    """Sweeps of 1 m across the goal line, 2 m from the goal, each 0.125 m further out.

    Every second sweep (20 s each at 0.05 m/s) is on a new column of 0.25 m squares, so fresh
    ground comes at least every 25 s: with no_progress_s = 60 s the old rule never ends it.
    The best is where |y| <= 0.216 m on the first sweep (d <= 2.062 - 0.05 m), at 5.7 s; it
    never gets closer. Squares count until 65.7 s: it ends 60 s after the last one counted,
    in [60, 125.7] s.
    """
    def path(k):
        sweep, f = divmod(k * DT / 20.0, 1.0)
        y = (f if sweep % 2 == 0 else 1.0 - f) - 0.5
        return -(2.0 + 0.125 * sweep), y     # the goal at (0, 0)
    k, end = _run_end(path, no_progress_s=60.0)
    assert end.kind == 'no_progress' and 60.0 <= k * DT <= 5.7 + 60.0 + 60.0 + DT
    stamps = [_ns(j) for j in range(round(600.0 / DT))]
    pts = [path(j) for j in range(len(stamps))]
    dist = [math.hypot(x, y) for x, y in pts]
    assert longest_without_progress_s(stamps, dist, positions=pts, detour_s=math.inf) < 30.0


def test_a_long_detour_that_gets_closer_in_the_end_goes_on():
    """A detour 3 m sideways (60 s) on fresh ground, then along the goal line: never ends.

    Start (5, 0), goal (0, 0), 0.05 m/s: up to (5, 3) (60 s, the distance grows to 5.83 m),
    then toward (0, 3): a new best (<= 4.95 m) at x <= 3.94 m, 21 s later; then down to the
    goal. 81 s without a new best, more than no_progress_s = 60 s: the distance alone would
    end it. The squares of the first leg count (they come within 60 s of the best), the last
    at y = 2.75 m (55.1 s); the new best comes at 81.3 s: 26.2 s without progress.
    """
    v = 0.05

    def path(k):
        s = v * k * DT   # the arc length driven
        if s <= 3.0:
            return 5.0, s
        if s <= 8.0:
            return 5.0 - (s - 3.0), 3.0
        return 0.0, max(0.0, 3.0 - (s - 8.0))

    end = RunEnd(10_000.0, DT, no_progress_s=60.0)
    k = 0
    while path(k) != (0.0, 0.0):
        x, y = path(k)
        assert end.update(_ns(k), False, math.hypot(x, y), position=(x, y)) is None
        k += 1
    stamps = [_ns(j) for j in range(k)]
    pts = [path(j) for j in range(k)]
    dist = [math.hypot(x, y) for x, y in pts]
    # the last square counted at k = 612, the new best at k = 903: 290 steps between
    assert longest_without_progress_s(stamps, dist, positions=pts) == pytest.approx(290 * DT)
    assert longest_without_progress_s(stamps, dist) > 80.0   # without the squares: 81 s
    clock = ProgressClock()
    for t, d, p in zip(stamps, dist, pts):
        clock.update(t, d, p)
        if t == _ns(778):   # 70.02 s: no new best since step 0
            assert clock.since_best_s(t) == pytest.approx(778 * DT)


# ----------------------------------------------------------------------------- headless

# goalside world 162 of seed 11 (rover_bringup.worlds, /work/camp/goalside_final): two discs
# of 0.69 m with a 0.68 m gap in front of the goal, a small one on the way
WORLD_162 = {'scenario': {
    'name': 'goalside-11-162', 'seed': 621700470,
    'start': [6.9699, 2.4611, 0.012454], 'goal': [10.893, -0.2254], 'duration_s': 405.3,
    'rough_regions': [
        {'x_m': 10.8682, 'y_m': 1.0426, 'radius_m': 0.69, 'strength_c_c': 2.3118,
         'sharpness_l_c': 40.0},
        {'x_m': 9.7017, 'y_m': -0.6607, 'radius_m': 0.69, 'strength_c_c': 1.5846,
         'sharpness_l_c': 40.0},
        {'x_m': 7.9464, 'y_m': 1.5736, 'radius_m': 0.3481, 'strength_c_c': 2.2607,
         'sharpness_l_c': 40.0}],
    'landmarks': [[5.2503, 1.1071], [7.6769, -0.5068], [7.4056, -0.0773],
                  [7.0094, 0.1215]]}}


def test_goalside_world_162_ends_as_no_progress(tmp_path):
    """World 162 wanders between the two discs by the goal and ends as no progress.

    It reaches 1.25 m of the goal at 161.7 s, then wanders between the discs (new squares
    up to 187 s after that best): it used to end by its duration (405.3 s, exit 1); now it ends
    no_progress_s = 120 s after the last square counted (168.6 s), at 288.6 s (exit 8).
    """
    scenario = tmp_path / 'world_162.yaml'
    scenario.write_text(yaml.safe_dump(WORLD_162))
    res = run(resolve_all(PARAMS, scenario), keep_rows=False)
    s = res.summary
    assert res.end_kind == 'no_progress' and EXIT_CODES[res.end_kind] == 8
    assert s['end_reason'] == 'no progress for 120 s'
    assert s['sim_time_s'] < 300.0 and s['goal_claim'] is None and not s['success']
    assert s['longest_without_progress_s'] >= 120.0
    assert s['longest_without_closer_s'] == pytest.approx(s['sim_time_s'] - 161.73, abs=0.1)
