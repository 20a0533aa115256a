"""World generator ranges and truth-based metrics, against hand values and closed forms."""
from __future__ import annotations

import math
from pathlib import Path

import numpy as np
import pytest
from scipy.stats import chi2

from rover_bringup import metrics, worlds
from rover_bringup.runner import make_row
from rover_bringup.config import resolve_all
from rover_common.scenario import load_scenario
from rover_sim import settings as sim_settings
from rover_sim.settings import build_sensor, build_sim

CONFIG = Path(__file__).resolve().parent.parent / 'src' / 'rover_bringup' / 'config'
PARAMS = CONFIG / 'params.yaml'


# ----------------------------------------------------------------------------- worlds

@pytest.mark.parametrize('profile', ('standard', 'hard'))
def test_worlds_respect_their_documented_ranges(profile):
    rg = worlds._RANGES[profile]
    n_discs, n_lm = set(), set()
    for i in range(150):
        s = worlds.generate_world(7, i, profile)
        (sx, sy, psi0), (gx, gy) = s.start, s.goal
        d = math.hypot(gx - sx, gy - sy)
        assert rg['distance'][0] - 1e-3 <= d <= rg['distance'][1] + 1e-3
        assert rg['discs'][0] <= len(s.rough_regions) <= rg['discs'][1]
        assert rg['landmarks'][0] <= len(s.landmarks) <= rg['landmarks'][1]
        ux, uy = (gx - sx) / d, (gy - sy) / d
        # start heading within 90 deg of the goal line
        assert abs(math.remainder(psi0 - math.atan2(uy, ux), 2 * math.pi)) <= math.pi / 2 + 1e-6
        for r in s.rough_regions:
            assert rg['radius'][0] - 1e-3 <= r.radius_m <= rg['radius'][1] + 1e-3
            assert 1.2 - 1e-3 <= r.strength_c_c <= 2.5 + 1e-3
            for px, py in ((sx, sy), (gx, gy)):  # start and goal outside every disc, with margin
                assert math.hypot(px - r.x_m, py - r.y_m) >= r.radius_m + worlds.CLEARANCE_M - 1e-3
        for lx, ly in s.landmarks:
            across = abs(-(lx - sx) * uy + (ly - sy) * ux)
            assert 0.6 - 1e-3 <= across <= 2.5 + 1e-3
        n_discs.add(len(s.rough_regions))
        n_lm.add(len(s.landmarks))
    assert n_discs == set(range(rg['discs'][0], rg['discs'][1] + 1))
    assert min(n_lm) == rg['landmarks'][0] and max(n_lm) == rg['landmarks'][1]


def test_some_worlds_have_a_disc_just_before_the_goal():
    near = 0
    for i in range(200):
        s = worlds.generate_world(3, i, 'standard')
        g = np.array(s.goal)
        near += any(1.0 - 0.61 <= np.hypot(*(g - (r.x_m, r.y_m))) <= 1.6 + 0.61
                    and np.hypot(*(g - (r.x_m, r.y_m))) - r.radius_m < 1.3
                    for r in s.rough_regions)
    assert 30 <= near <= 120  # probability 0.3 of such a disc (binomial, 200 draws)


def test_world_depends_only_on_seed_and_index(tmp_path):
    a = worlds.generate_world(5, 17, 'hard')
    for i in range(5):
        worlds.generate_world(5, i, 'standard')  # other draws in between change nothing
    assert worlds.generate_world(5, 17, 'hard') == a
    assert worlds.generate_world(6, 17, 'hard') != a
    p = worlds.write_scenario(a, tmp_path / 'w.yaml')
    assert load_scenario(p) == a


def test_mixed_alternates_and_bad_names_fail():
    assert [worlds.profile_for(i, 'mixed') for i in range(4)] == ['standard', 'hard'] * 2
    with pytest.raises(worlds.WorldError, match='worlds must be one of'):
        worlds.profile_for(0, 'easy')


# ----------------------------------------------------------------------------- metrics

def _row(t, x, y, psi=0.0, *, est=None, cov=(1e-4, 0.0, 0.0, 1e-4, 0.0, 1e-4), det=False,
         hold=False):
    class S:  # duck-typed true state
        x_m, y_m, psi_rad, v_mps, omega_radps = x, y, psi, 0.05, 0.0
    e = est or (x, y, psi)
    v = (0.0, 0.0) if hold else (0.05, 0.0)
    return make_row(t=t, state=S, est=e, z_t1_hat=0.0, z_r1_hat=0.0, detected=det,
                    setpoint=(x, y, psi), velocity=v, thrust=(0.0, 0.0), landmarks=0, est_cov=cov)


def test_pose_nees_hand_value():
    # diagonal P: e^T P^-1 e = sum e_i^2 / P_ii
    r = _row(0.0, 1.0, 2.0, 0.1, est=(1.1, 1.8, 0.15), cov=(0.01, 0.0, 0.0, 0.04, 0.0, 0.0025))
    assert metrics.pose_nees(r) == pytest.approx(
        0.1 ** 2 / 0.01 + 0.2 ** 2 / 0.04 + 0.05 ** 2 / 0.0025)
    # full P against numpy
    cov = np.array([[0.02, 0.005, 0.001], [0.005, 0.03, -0.002], [0.001, -0.002, 0.004]])
    e = np.array([0.05, -0.1, 0.03])
    r = _row(0.0, 0.0, 0.0, 0.0, est=tuple(e), cov=(cov[0, 0], cov[0, 1], cov[0, 2], cov[1, 1],
                                                    cov[1, 2], cov[2, 2]))
    assert metrics.pose_nees(r) == pytest.approx(e @ np.linalg.solve(cov, e))
    # heading error wraps: 179 deg vs -179 deg is 2 deg
    r = _row(0.0, 0.0, 0.0, math.radians(179), est=(0.0, 0.0, math.radians(-179)),
             cov=(1.0, 0.0, 0.0, 1.0, 0.0, 1.0))
    assert metrics.pose_nees(r) == pytest.approx(math.radians(2) ** 2)
    assert metrics.pose_nees(_row(0.0, 0, 0, cov=(1.0, 0.0, 0.0, 1.0, 0.0, -1.0))) is None


def test_nees_band_closed_form_and_coverage():
    lo, hi = metrics.nees_band(3, 1)
    assert (lo, hi) == pytest.approx((0.2158, 9.3484), abs=1e-4)
    lo, hi = metrics.nees_band(3, 200)
    assert (lo, hi) == pytest.approx((chi2.ppf(0.025, 600) / 200, chi2.ppf(0.975, 600) / 200))
    # coverage of the band by means of 50 chi2(3) draws: ~95 % (binomial bound over 2000 trials)
    rng = np.random.default_rng(0)
    lo, hi = metrics.nees_band(3, 50)
    means = rng.chisquare(3, size=(2000, 50)).mean(axis=1)
    cover = np.mean((means >= lo) & (means <= hi))
    assert abs(cover - 0.95) < 4 * math.sqrt(0.95 * 0.05 / 2000)


def test_landmark_duplicates_hand_values():
    true = [(0.0, 0.0), (5.0, 0.0)]
    assert metrics.landmark_duplicates([(0.1, 0.0), (5.0, 0.2)], true) == (0, 2)
    assert metrics.landmark_duplicates([(0.1, 0.0), (-0.2, 0.1), (5.0, 0.0)], true) == (1, 2)
    assert metrics.landmark_duplicates([(2.5, 0.0)], true) == (1, 0)   # spurious
    assert metrics.landmark_duplicates([], true) == (0, 0)


def test_landmark_duplicates_pair_one_to_one():
    # two true landmarks 0.06 m apart, each mapped 0.05 m off toward the other's side: the
    # nearest true landmark of both mapped ones is the second; one to one, neither is a duplicate
    true = [(0.0, 0.0), (0.06, 0.0)]
    assert metrics.landmark_duplicates([(0.05, 0.0), (0.11, 0.0)], true) == (0, 2)
    # a real duplicate beside them: three mapped, two true
    assert metrics.landmark_duplicates([(0.05, 0.0), (0.11, 0.0), (0.2, 0.0)], true) == (1, 2)
    # an augmenting path two long: a -> t1 first, b (only t1 in reach) takes t1, a moves to t0;
    # c (t0 and t2 in reach) then needs t2
    true = [(0.0, 0.0), (0.45, 0.0), (0.0, 0.9)]
    mapped = [(0.3, 0.0), (0.9, 0.0), (0.0, 0.45)]
    assert metrics.landmark_duplicates(mapped, true) == (0, 3)
    # a non-finite mapped landmark is spurious, not an error
    assert metrics.landmark_duplicates([(math.nan, 0.0), (0.0, 0.01)], [(0.0, 0.0)]) == (1, 1)
    # nothing within LANDMARK_MATCH_M pairs
    assert metrics.landmark_duplicates([(0.0, metrics.LANDMARK_MATCH_M + 0.01)], [(0.0, 0.0)]) \
        == (1, 0)


@pytest.fixture(scope='module')
def one_disc(tmp_path_factory):
    """Build the simulator and sensor of a world with one disc of radius 0.5 m at (3, 0)."""
    from rover_common.scenario import RegionSpec, Scenario
    s = Scenario(name='t', seed=1, start=(0.0, 0.0, 0.0), goal=(6.0, 0.0), duration_s=100.0,
                 rough_regions=(RegionSpec(x_m=3.0, y_m=0.0, radius_m=0.5),),
                 landmarks=((1.0, 1.0), (4.0, -1.0), (20.0, 20.0)))
    p = worlds.write_scenario(s, tmp_path_factory.mktemp('w') / 's.yaml')
    values = resolve_all(PARAMS, p)
    sim = build_sim(sim_settings.apply_scenario(values['simulator'])[0])
    sensor = build_sensor(sim_settings.apply_scenario(values['range_bearing_sensor'])[0])
    return sim, sensor


def _summary(sim, sensor, rows, final=()):
    return metrics.summarize(rows, sim=sim, goal=(6.0, 0.0), tolerance_m=0.3, scenario='t', seed=1,
                             mode='origin_free', landmarks_true=3, wall_s=1.0, sensor=sensor,
                             final_landmarks=list(final))


def test_summary_success_by_truth(one_disc):
    sim, sensor = one_disc
    # drives y = 1 past the disc (never enters), stops 0.34 m from the goal in truth
    rows = [_row(0.09 * k, 0.05 * k, 1.0 if k < 100 else 1.0 - 0.02 * (k - 100))
            for k in range(114)]
    rows[-1] = _row(rows[-1]['t_s'], 6.0, 0.34, hold=True)
    s = _summary(sim, sensor, rows, final=[(1.0, 1.0), (4.0, -1.0)])
    assert s['success'] and s['entered_regions'] == []
    assert s['final_true_distance_to_goal_m'] == pytest.approx(0.34)
    assert s['landmarks_seen'] == 2 and s['duplicate_landmarks'] == 0  # (20, 20) is never in range
    assert s['nees_mean'] == pytest.approx(0.0)
    # 0.36 m from the goal in truth is a failure, whatever the estimate says
    rows[-1] = _row(rows[-1]['t_s'], 6.0, 0.36, est=(6.0, 0.0, 0.0), hold=True)
    s = _summary(sim, sensor, rows)
    assert s['goal_reached'] and not s['success'] and not s['success_checks']['true_goal']


def test_predicted_success_probability_isotropic_closed_form(one_disc):
    # final estimate on the goal with P_xy = s^2 I: P(|p - g| <= R) = 1 - exp(-R^2 / (2 s^2)),
    # R = tolerance 0.3 + 0.05 m (quadrature error 4e-7); the truth (0.2 m off) plays no part
    sim, sensor = one_disc
    s2 = 0.15 ** 2
    want = 1.0 - math.exp(-0.35 ** 2 / (2.0 * s2))          # 0.93439...
    last = _row(9.0, 6.0, 0.2, est=(6.0, 0.0, 0.0), cov=(s2, 0.0, 0.0, s2, 0.0, 1e-4), hold=True)
    assert metrics.predicted_success_probability(last, (6.0, 0.0), 0.35) == pytest.approx(
        want, abs=1e-6)
    rows = [_row(0.09 * k, 0.05 * k, 0.0) for k in range(100)] + [last]
    assert _summary(sim, sensor, rows)['predicted_success_probability'] == pytest.approx(
        want, abs=1e-6)
    # a point estimate: 1 inside the success disc, 0 outside
    point = (0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
    assert metrics.predicted_success_probability(
        _row(9.0, 6.0, 0.0, est=(6.0, 0.34, 0.0), cov=point), (6.0, 0.0), 0.35) == 1.0
    assert metrics.predicted_success_probability(
        _row(9.0, 6.0, 0.0, est=(6.0, 0.36, 0.0), cov=point), (6.0, 0.0), 0.35) == 0.0
    assert metrics.predicted_success_probability({'x_est_m': 6.0, 'y_est_m': 0.0},
                                                 (6.0, 0.0), 0.35) is None
    # the SLAM final error <= 0.10 m under N(0, s^2 I): 1 - exp(-0.1^2 / (2 s^2)), whatever
    # the estimate's offset from the goal
    want_slam = 1.0 - math.exp(-0.10 ** 2 / (2.0 * s2))     # 0.19926...
    assert metrics.predicted_error_within_probability(last, 0.10) == pytest.approx(
        want_slam, abs=1e-6)
    assert _summary(sim, sensor, rows)['predicted_slam_final_error_ok_probability'] == (
        pytest.approx(want_slam, abs=1e-6))
    assert metrics.predicted_error_within_probability({'x_est_m': 6.0}, 0.10) is None


def test_summary_entry_latency_and_penetration(one_disc):
    sim, sensor = one_disc
    # straight along y = 0 through the disc edge at x = 2.5; depth 0.205 m at x = 2.705
    xs = [2.005 + 0.01 * k for k in range(71)]
    det_from = 2.55  # detection raised once the centre is 5 cm inside
    rows = [_row(0.09 * k, x, 0.0, det=x >= det_from) for k, x in enumerate(xs)]
    s = _summary(sim, sensor, rows)
    (e,) = s['entered_regions']
    # entered when the depth first exceeds 2 cm: x = 2.525 (k = 52); detected at x = 2.555
    assert e['entry_time_s'] == pytest.approx(0.09 * 52)
    assert e['detection_latency_s'] == pytest.approx(0.09 * 3)
    assert s['max_depth_in_rough_m'] == pytest.approx(0.205)
    assert (not s['success_checks']['penetration']
            and s['success_checks']['entered_regions_detected'])
    # never detected: late
    rows = [_row(0.09 * k, x, 0.0) for k, x in enumerate(xs)]
    s = _summary(sim, sensor, rows)
    assert s['regions_detected_late'] == 1 and not s['success_checks']['entered_regions_detected']
