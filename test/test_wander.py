"""Issue 17: a wander that re-drives its own tracks, never closer, ends as no progress.

The no-progress rule (``rover_common.run_end``) also counts the time spent, since the distance
to the goal last reached a new best, on ground already driven (a square first entered more
than ``PROGRESS_FRESH_S`` before), however often a fresh square comes. Hand-made step
sequences with hand-derived end steps, and goalside world 162 of seed 11 headless: with the
earlier circulation, the wanderer between two discs by the goal that used to end by its
duration; with the discs one obstacle for the circulation (``circulation_cluster_gap_m``), it
reaches the goal.
"""
from __future__ import annotations

import math
from pathlib import Path

import pytest
import yaml

from rover_bringup.config import resolve_all
from rover_bringup.runner import run
from rover_common.run_end import (EXIT_CODES, PROGRESS_FRESH_S, ProgressClock, RunEnd,
                                  longest_without_progress_s)

PARAMS = Path(__file__).resolve().parent.parent / 'src/rover_bringup/config/params.yaml'
DT = 0.09
NS = 10 ** 9


def _ns(k: int) -> int:
    return round(k * DT * NS)


def _run_end(path, goal=(0.0, 0.0), no_progress_s=60.0, duration_s=10_000.0):
    """Feed ``path(k) -> (x, y)`` to a RunEnd; return (the step it ends at, the end)."""
    end, k = RunEnd(duration_s, DT, no_progress_s=no_progress_s), 0
    while True:
        x, y = path(k)
        if end.update(_ns(k), False, math.hypot(x - goal[0], y - goal[1]),
                      position=(x, y)) is not None:
            return k, end
        k += 1


def test_fresh_ground_is_ours_and_twenty_seconds():
    assert PROGRESS_FRESH_S == 20.0
    assert ProgressClock().fresh_s == PROGRESS_FRESH_S


def test_time_on_old_ground_ends_a_run_that_finds_a_fresh_square_every_30_s():
    """In square A from step 0, one step in a new square every 333 steps (29.97 s), never closer.

    The time since the last progress never exceeds 29.97 s (the old rule alone never ends it
    with no_progress_s = 60 s). Steps in A count as old ground once A was first entered more
    than 20 s before: from k = 223 (20.07 s), one period each; the steps in new squares
    (k = 333, 666, ...) do not. 60 s is 667 periods (666 give 59.94 s): 667 old steps after
    k = 222, with k = 333 and 666 between, end the run at k = 222 + 667 + 2 = 891 (80.19 s).
    """
    def position(k):
        m, r = divmod(k, 333)
        return (0.1 + 0.25 * m, 0.1) if r == 0 and m > 0 else (0.1, 0.1)

    end, k = RunEnd(10_000.0, DT, no_progress_s=60.0), 0
    while end.update(_ns(k), False, 5.0, position=position(k)) is None:
        k += 1
    assert end.kind == 'no_progress' and end.reason == 'no progress for 60 s'
    assert k == 891
    # the old rule alone: the time since the last progress, at most 332 periods
    clock = ProgressClock(fresh_s=math.inf)
    assert max(clock.update(_ns(j), 5.0, position(j)) for j in range(3000)) == pytest.approx(
        332 * DT)
    # a new best resets the time on old ground: 0.05 m closer every 60 s never ends it
    end = RunEnd(10_000.0, DT, no_progress_s=60.0)
    assert all(end.update(_ns(j), False, 5.0 - 0.05 * (j // 600), position=position(j)) is None
               for j in range(3000))


def test_a_back_and_forth_wander_drifting_onto_fresh_ground_ends():
    """Sweeps of 1 m across the goal line, 2 m from the goal, each 0.125 m further out.

    Every second sweep (20 s each at 0.05 m/s) is on a new column of 0.25 m squares, so fresh
    ground comes at least every 25 s: with no_progress_s = 60 s the old rule never ends it.
    It never gets closer after 5.7 s (|y| <= 0.216 m on the first sweep: d <= 2.062 - 0.05 m).
    Each second sweep re-drives the squares of the one before it in reverse: its last two
    squares (10 s), first entered 25-40 s before, are old ground, 10 s per 40-s cycle: 60 s of
    it after six cycles, about 260 s (asserted: within twelve, 5 s per cycle, plus 40 s).
    """
    def path(k):
        sweep, f = divmod(k * DT / 20.0, 1.0)
        y = (f if sweep % 2 == 0 else 1.0 - f) - 0.5
        return -(2.0 + 0.125 * sweep), y     # the goal at (0, 0)
    k, end = _run_end(path)
    assert end.kind == 'no_progress' and 240.0 <= k * DT <= 40.0 + 480.0
    stamps = [_ns(j) for j in range(round(800.0 / DT))]
    pts = [path(j) for j in range(len(stamps))]
    dist = [math.hypot(x, y) for x, y in pts]
    assert longest_without_progress_s(stamps, dist, positions=pts, fresh_s=math.inf) < 30.0


def test_a_long_detour_on_fresh_ground_that_gets_closer_in_the_end_goes_on():
    """A U-shaped detour 4 m sideways, then along the goal line: 122 s without a new best.

    Start (5, 0), goal (0, 0), 0.05 m/s: up to (5, 4) (80 s, the distance grows to 6.4 m),
    then toward (-1, 4): a new best (<= 4.95 m) at x <= 2.92 m, 41.6 s later; then down to
    (0, 0)... every square on the way is new: no old ground, a fresh square every 5 s. The
    distance alone (a clock on the best) would end it at 60 s.
    """
    v = 0.05

    def path(k):
        s = v * k * DT   # the arc length driven
        if s <= 4.0:
            return 5.0, s
        if s <= 9.0:
            return 5.0 - (s - 4.0), 4.0
        return 0.0, max(0.0, 4.0 - (s - 9.0))

    end, clock = RunEnd(10_000.0, DT, no_progress_s=60.0), ProgressClock()
    k, since_best = 0, 0.0
    while path(k) != (0.0, 0.0):
        x, y = path(k)
        assert end.update(_ns(k), False, math.hypot(x, y), position=(x, y)) is None
        clock.update(_ns(k), math.hypot(x, y), (x, y))
        since_best = max(since_best, clock.since_best_s(_ns(k)))
        k += 1
    assert since_best == pytest.approx(121.6, abs=0.1) and clock.old_ground_ns == 0
    stamps = [_ns(j) for j in range(k)]
    pts = [path(j) for j in range(k)]
    dist = [math.hypot(x, y) for x, y in pts]
    assert longest_without_progress_s(stamps, dist, positions=pts) <= 5.0 + DT
    assert longest_without_progress_s(stamps, dist) > 120.0   # without the squares


# ----------------------------------------------------------------------------- headless

# goalside world 162 of seed 11 (rover_bringup.worlds; campaign --seed 11 --worlds goalside):
# two discs of 0.69 m with a 0.68 m gap in front of the goal, a small one on the way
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


def _world_162(tmp_path, **guidance):
    scenario = tmp_path / 'world_162.yaml'
    scenario.write_text(yaml.safe_dump(WORLD_162))
    return run(resolve_all(PARAMS, scenario, {'potential_guidance': guidance}), keep_rows=False)


def test_goalside_world_162_ends_as_no_progress(tmp_path):
    """With the earlier circulation (``circulation_cluster_gap_m: 0``) it ends as no progress.

    It gets nearest the goal at 158.8 s, then wanders between the discs, re-driving its
    tracks with a fresh square now and then (the last 187 s after that best): it used to end by
    its duration (405.3 s, exit 1); now its time on old ground since that best reaches
    no_progress_s = 120 s at 345.5 s (exit 8; at 336.1 s with approach_speed_floor_mps 0.03).
    """
    res = _world_162(tmp_path, circulation_cluster_gap_m=0.0)
    s = res.summary
    assert res.end_kind == 'no_progress' and EXIT_CODES[res.end_kind] == 8
    assert s['end_reason'] == 'no progress for 120 s'
    assert s['sim_time_s'] == pytest.approx(345.51) and s['goal_claim'] is None
    assert not s['success']
    assert s['longest_without_progress_s'] >= 120.0
    assert s['longest_without_closer_s'] == pytest.approx(s['sim_time_s'] - 158.76, abs=0.1)


def test_goalside_world_162_reaches_the_goal_round_the_two_discs(tmp_path):
    """The two discs are one obstacle for the circulation: it goes round, not to and fro.

    Their remembered points come 1.18 m apart (<= circulation_cluster_gap_m = 1.45 m), and the
    side made its one flip (circulation_cluster_flips) at the first disc (115.4 s, to +1, CCW):
    at the second it holds, round that disc's far side to the goal. Meeting that disc head-on
    (158.2 s), the back-out gets the held side's tangent (backout_circulation_gain): the rover
    leaves the edge along it at once, 1.35 s on rough ground, 8 detection onsets, goal at
    289.71 s (exit 0; 303.21 s with approach_speed_floor_mps 0.03), never deeper than 0.015 m.
    """
    res = _world_162(tmp_path)
    s = res.summary
    assert res.end_kind == 'goal' and EXIT_CODES[res.end_kind] == 0
    assert s['success'] and s['goal_claim'] == 'reached' and not s['false_claim']
    assert s['goal_reached_time_s'] == pytest.approx(289.71)
    assert s['final_true_distance_to_goal_m'] <= 0.3
    assert s['time_in_rough_s'] <= 5.0 and s['detections'] <= 10
    assert s['max_depth_in_rough_m'] <= 0.05 and s['false_detections_on_normal_ground'] == 0


# goalside world 24 of seed 29 (campaign --n 25 --seed 29 --worlds goalside): world 162's twin,
# two 0.72 m discs with a 0.62 m gap before the goal
WORLD_24 = {'scenario': {
    'name': 'goalside-29-24', 'seed': 226441598,
    'start': [4.6786, 1.8048, 2.538057], 'goal': [1.1207, 5.3464], 'duration_s': 421.2,
    'rough_regions': [
        {'x_m': 0.8108, 'y_m': 4.2002, 'radius_m': 0.72, 'strength_c_c': 1.2888,
         'sharpness_l_c': 40.0},
        {'x_m': 2.2655, 'y_m': 5.6616, 'radius_m': 0.72, 'strength_c_c': 1.3471,
         'sharpness_l_c': 40.0},
        {'x_m': 3.0475, 'y_m': 3.1033, 'radius_m': 0.7243, 'strength_c_c': 2.1065,
         'sharpness_l_c': 40.0}],
    'landmarks': [[3.7553, 3.6588], [3.6872, 5.7294], [6.1731, 2.8103]]}}


def test_goalside_world_24_of_seed_29_reaches_the_goal_in_time(tmp_path):
    """World 162's twin: with the earlier back-out it arrived 0.193 m off as its 421.2 s ran out.

    (exit 1, no goal claim, 78.66 s on rough ground, 55 onsets); now the goal at 324.36 s with a
    claim (356.04 s with approach_speed_floor_mps 0.03), 7.65 s on rough ground.
    """
    scenario = tmp_path / 'world_24.yaml'
    scenario.write_text(yaml.safe_dump(WORLD_24))
    res = run(resolve_all(PARAMS, scenario, {}), keep_rows=False)
    s = res.summary
    assert res.end_kind == 'goal' and EXIT_CODES[res.end_kind] == 0
    assert s['success'] and s['goal_claim'] == 'reached' and not s['false_claim']
    assert s['goal_reached_time_s'] == pytest.approx(324.36)
    assert s['time_in_rough_s'] <= 15.0 and s['false_detections_on_normal_ground'] == 0
    assert s['max_depth_in_rough_m'] <= 0.05
