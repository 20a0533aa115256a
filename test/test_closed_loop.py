"""Closed loop on the paper scenario through the headless runner (resolve_all + run).

The metrics are recomputed here from the trajectory rows and the scenario geometry (the
disc of eq. 44-45), not taken from the runner's summary alone.
"""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from rover_bringup.config import resolve_all
from rover_bringup.runner import run

CONFIG = Path(__file__).resolve().parent.parent / 'src' / 'rover_bringup' / 'config'
PARAMS = CONFIG / 'params.yaml'
SCENARIO = CONFIG / 'scenario_paper.yaml'
SEEDS = (1, 2, 3)
HALF_GAUGE = 0.055
THRESHOLD_ON = 0.4
THRESHOLD_OFF = 0.35


def _geometry():
    sc = yaml.safe_load(SCENARIO.read_text())['scenario']
    (region,) = sc['rough_regions']
    return region['x_m'], region['y_m'], region['radius_m'], tuple(sc['goal'])


CX, CY, RADIUS, GOAL = _geometry()


@pytest.fixture(scope='module')
def scenario_files(tmp_path_factory):
    """Write the paper scenario with only the seed changed, one file per seed."""
    doc = yaml.safe_load(SCENARIO.read_text())
    out = {}
    for seed in SEEDS:
        doc['scenario']['seed'] = seed
        p = tmp_path_factory.mktemp(f'seed{seed}') / 'scenario.yaml'
        p.write_text(yaml.safe_dump(doc))
        out[seed] = p
    return out


_CACHE: dict = {}


def _run(scenario_files, seed, mode='origin_free', max_steps=None):
    key = (seed, mode, max_steps)
    if key not in _CACHE:
        values = resolve_all(PARAMS, scenario_files[seed],
                             {'potential_guidance': {'avoidance_mode': mode}})
        _CACHE[key] = run(values, max_steps=max_steps)
    return _CACHE[key]


def _arrays(rows, *keys):
    return [np.array([r[k] for r in rows]) for k in keys]


def _rho(x, y):
    return np.hypot(x - CX, y - CY)


@pytest.mark.parametrize('seed', SEEDS)
def test_origin_free_detects_avoids_and_reaches_goal(scenario_files, seed):
    res = _run(scenario_files, seed)
    s, rows = res.summary, res.rows
    assert s['seed'] == seed and s['avoidance_mode'] == 'origin_free'
    t, x, y, psi, zh, det = _arrays(rows, 't_s', 'x_m', 'y_m', 'psi_rad', 'z_t1_hat', 'detected')
    assert np.allclose(np.diff(t), 0.09, atol=1e-9)
    rho = _rho(x, y)

    # detection: first onset between 10 and 25 s (paper: ~15 s), at the disc
    onsets = np.nonzero(np.diff(np.concatenate([[0.0], det])) > 0.5)[0]
    assert len(onsets) >= 1
    t_first = t[onsets[0]]
    assert 10.0 <= t_first <= 25.0
    assert s['first_detection_time_s'] == pytest.approx(t_first)
    # zero false detections: every onset happens with a track (centre +- b) touching the disc
    for k in onsets:
        nx, ny = -math.sin(psi[k]) * HALF_GAUGE, math.cos(psi[k]) * HALF_GAUGE
        closest = min(_rho(x[k] + sx * nx, y[k] + sx * ny) for sx in (-1.0, 0.0, 1.0))
        # indicator >= 0.05 <=> rho <= r + ln(19)/L_c = r + 0.0736
        assert closest <= RADIUS + math.log(19.0) / 40.0, f'onset at t={t[k]:.2f} s off the disc'
    assert s['false_detections_on_normal_ground'] == 0

    # the observer output on normal ground stays below the release threshold, and rises
    # above the detection threshold at the disc (Fig. 7)
    normal = rho > RADIUS + 0.3
    assert np.max(np.abs(zh[normal])) < THRESHOLD_OFF
    assert np.max(np.abs(zh[rho < RADIUS + 0.2])) > THRESHOLD_ON

    # avoidance: little time inside (indicator >= 0.5 <=> rho <= r), shallow penetration
    time_in = 0.09 * np.count_nonzero(rho <= RADIUS)
    depth = max(0.0, RADIUS - rho.min())
    assert time_in < 5.0
    assert depth < 0.1
    assert s['time_in_rough_s'] == pytest.approx(time_in, abs=0.09 + 1e-9)
    assert s['max_depth_in_rough_m'] == pytest.approx(depth, abs=1e-9)

    # reaches the goal (tolerance 0.3 m on the SLAM pose; the truth may differ by the SLAM error)
    assert s['goal_reached']
    final = math.hypot(x[-1] - GOAL[0], y[-1] - GOAL[1])
    assert final < 0.3 + 0.05
    assert s['final_true_distance_to_goal_m'] == pytest.approx(final, abs=0.01)

    # the thrust commands respect the per-track limit |F_i| <= 0.6 N
    u, m = _arrays(rows, 'u_c_n', 'm_c_nm')
    f1, f2 = 0.5 * (u + m / HALF_GAUGE), 0.5 * (u - m / HALF_GAUGE)
    assert np.max(np.abs(f1)) <= 0.6 + 1e-9 and np.max(np.abs(f2)) <= 0.6 + 1e-9


def test_paper_form_drives_through_the_region(scenario_files):
    """Eqs. (32)-(33) as printed: the centre (X + R u)/f lands metres away -> no avoidance."""
    res = _run(scenario_files, 1, mode='paper')
    s = res.summary
    assert s['avoidance_mode'] == 'paper'
    t, x, y, det = _arrays(res.rows, 't_s', 'x_m', 'y_m', 'detected')
    rho = _rho(x, y)
    assert 10.0 <= t[np.argmax(det > 0.5)] <= 25.0  # it does detect ...
    depth = RADIUS - rho.min()
    assert depth > 0.3  # ... and drives deep into the disc anyway
    assert s['max_depth_in_rough_m'] == pytest.approx(depth, abs=1e-9)
    # far longer inside than the origin-free form
    origin_free_s = _run(scenario_files, 1).summary['time_in_rough_s']
    assert 0.09 * np.count_nonzero(rho <= RADIUS) > 2 * origin_free_s + 5.0


def test_same_seed_gives_identical_rows(scenario_files):
    full = _run(scenario_files, 1).rows
    again = _run(scenario_files, 1, max_steps=400).rows     # 36 s: covers detection and avoidance
    assert len(again) == 401
    assert again == full[:401]


def test_different_seeds_differ(scenario_files):
    a, b = _run(scenario_files, 1).rows, _run(scenario_files, 2).rows
    xa, = _arrays(a[:300], 'x_m')
    xb, = _arrays(b[:300], 'x_m')
    assert not np.array_equal(xa, xb)
    # same start and geometry: the runs differ only through the seeded noise
    assert a[0]['x_m'] == b[0]['x_m'] == 1.0 and a[0]['y_m'] == b[0]['y_m'] == 3.0
    assert a[0]['z_t1_hat'] == b[0]['z_t1_hat'] == 0.0     # observer initial state [0 0 0]
