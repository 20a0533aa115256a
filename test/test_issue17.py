"""Issue 17: honest goal claims, no progress, calibration figures, the long/goalside worlds.

Hand values and closed forms for the pure parts (goal claim, run end, velocity codec, metrics,
world ranges); one fixed-seed mini campaign of the new profiles, judged on the true state.
"""
from __future__ import annotations

import json
import math

import numpy as np
import pytest
from scipy.stats import binom

from rover_bringup import campaign, metrics, worlds
from rover_bringup.runner import make_row
from rover_common.messages import CODECS, BadMessage, Velocity
from rover_common.run_end import RunEnd, longest_without_progress_s
from rover_guidance.config import GuidanceError
from rover_guidance.goal_claim import (ClaimConfig, GoalClaim, GoalStatus, probability_within_m,
                                       radius95_m)
from rover_guidance.settings import claim_config, default_values

DT = 0.09
NS = 10 ** 9


def _claim(**kw):
    base = dict(goal_x_m=0.0, goal_y_m=0.0, goal_stop_radius_m=0.15, min_stop_radius_m=0.05,
                claim_radius_m=0.35, claim_rule='radius',
                relocalise_attempts=1, relocalise_range_m=1.5, relocalise_timeout_s=10.0,
                dt_s=DT, stop_sigma_scale=1.0)   # the hand values below: no margin
    base.update(kw)
    return GoalClaim(ClaimConfig(**base))


# ----------------------------------------------------------------------------- goal claim

def test_radius95_hand_values():
    assert radius95_m(0.01, 0.0, 0.01) == pytest.approx(math.sqrt(5.991464547107979) * 0.1)
    # the larger eigenvalue of [[0.02, 0.01], [0.01, 0.02]] is 0.03
    assert radius95_m(0.02, 0.01, 0.02) == pytest.approx(math.sqrt(5.991464547107979 * 0.03))


def test_claim_is_certain_only_with_a_small_enough_radius():
    # d = 0.1 and r95 = 0.245 sigma/0.1: sigma 0.1 -> 0.1 + 0.245 = 0.345 <= 0.35: reached
    c = _claim()
    assert c.update(0.1, 0.0, (0.01, 0.0, 0.01), []) == (0.0, 0.0)
    assert c.status is GoalStatus.REACHED and c.holding
    assert c.radius95_m == pytest.approx(0.2448, abs=1e-4)
    # sigma 0.11: r95 0.269 leaves 0.081 m: the stop radius shrinks to it, then reached
    c = _claim()
    c.update(0.1, 0.0, (0.0121, 0.0, 0.0121), [])
    assert c.status is GoalStatus.DRIVING and c.stop_radius_m == pytest.approx(0.35 - 0.2692,
                                                                            abs=1e-4)
    c.update(0.07, 0.0, (0.0121, 0.0, 0.0121), [])
    assert c.status is GoalStatus.REACHED
    # sigma 0.125: r95 0.306 leaves 0.044 < 0.05 m; no landmark to re-observe: uncertain
    c = _claim()
    c.update(0.1, 0.0, (0.015625, 0.0, 0.015625), [])
    assert c.status is GoalStatus.UNCERTAIN and c.holding and c.stop_radius_m == 0.15
    # outside the stop radius nothing is claimed; claim_radius_m = 0: by the estimate alone
    c = _claim()
    c.update(0.2, 0.0, (1e-6, 0.0, 1e-6), [])
    assert c.status is GoalStatus.DRIVING
    c = _claim(claim_radius_m=0.0)
    c.update(0.1, 0.0, (1.0, 0.0, 1.0), [])
    assert c.status is GoalStatus.REACHED


def _phi(z):
    return 0.5 * math.erfc(-z / math.sqrt(2.0))


@pytest.mark.parametrize('sigma', [0.01, 0.1, 0.143, 0.3])
def test_probability_within_isotropic_centred_closed_form(sigma):
    # |p - g| is Rayleigh: P(<= R) = 1 - exp(-R^2 / 2 sigma^2)
    want = 1.0 - math.exp(-0.35 ** 2 / (2 * sigma ** 2))
    assert probability_within_m(0.0, 0.0, sigma ** 2, 0.0, sigma ** 2, 0.35) == pytest.approx(
        want, abs=1e-6)


@pytest.mark.parametrize('angle', [0.0, 0.7, math.pi / 2, 2.5])
def test_probability_within_a_segment_closed_form(angle):
    # sigma_2 = 0 along the axis at ``angle``, offset m along it: Phi((R-m)/s) - Phi((-R-m)/s)
    s, m, c, sn = 0.17, 0.05, math.cos(angle), math.sin(angle)
    cov = (s * s * c * c, s * s * c * sn, s * s * sn * sn)
    want = _phi((0.35 - m) / s) - _phi((-0.35 - m) / s)
    assert probability_within_m(m * c, m * sn, *cov, 0.35) == pytest.approx(want, abs=1e-4)


def test_probability_within_matches_monte_carlo():
    rng = np.random.default_rng(17)
    cov = np.array([[0.012, 0.007], [0.007, 0.006]])
    off = np.array([0.08, -0.03])
    pts = rng.multivariate_normal(off, cov, size=200_000)
    mc = float(np.mean(np.hypot(pts[:, 0], pts[:, 1]) <= 0.35))
    got = probability_within_m(*off, cov[0, 0], cov[0, 1], cov[1, 1], 0.35)
    assert abs(got - mc) <= 4 * math.sqrt(mc * (1 - mc) / 200_000) + 1e-4
    # far away: nothing; a point covariance: an indicator
    assert probability_within_m(5.0, 0.0, 1e-4, 0.0, 1e-4, 0.35) == 0.0
    assert probability_within_m(0.3, 0.0, 0.0, 0.0, 0.0, 0.35) == 1.0


def test_probability_rule_claims_a_thin_ellipse_the_radius_rule_refuses():
    # dead reckoning leaves a thin ellipse across the track: sigma 0.16 m across, 0.02 along.
    # r95 = 0.39 m > 0.35 (radius rule: uncertain), but the mass of the claim disc is 97 %.
    cov = (0.02 ** 2, 0.0, 0.16 ** 2)
    assert radius95_m(*cov) > 0.35
    assert probability_within_m(0.0, 0.0, *cov, 0.35) > 0.95
    strict, exact = _claim(), _claim(claim_rule='probability', confidence=0.95)
    strict.update(0.04, 0.0, cov, [])
    exact.update(0.04, 0.0, cov, [])
    assert strict.status is GoalStatus.UNCERTAIN
    assert exact.status is GoalStatus.REACHED
    # isotropic sigma 0.15: 0.934 at the goal itself: uncertain under either rule
    iso = _claim(claim_rule='probability', confidence=0.95)
    iso.update(0.0, 0.0, (0.0225, 0.0, 0.0225), [])
    assert iso.status is GoalStatus.UNCERTAIN
    # sigma 0.13 (r95 0.318): the stop radius shrinks until the worst offset holds 95 %
    c = _claim(claim_rule='probability', confidence=0.95)
    c.update(0.14, 0.0, (0.0169, 0.0, 0.0169), [])
    assert c.status is GoalStatus.DRIVING and 0.05 < c.stop_radius_m < 0.14
    r = c.stop_radius_m
    assert probability_within_m(r, 0.0, 0.0169, 0.0, 0.0169, 0.35) == pytest.approx(0.95,
                                                                                  abs=1e-4)
    c.update(r - 0.01, 0.0, (0.0169, 0.0, 0.0169), [])
    assert c.status is GoalStatus.REACHED
    # at 0.99 (the default) sigma 0.13 holds nowhere (0.973 at the goal itself): uncertain
    assert probability_within_m(0.0, 0.0, 0.0169, 0.0, 0.0169, 0.35) < 0.99
    c99 = _claim(claim_rule='probability', confidence=0.99)
    c99.update(0.04, 0.0, (0.0169, 0.0, 0.0169), [])
    assert c99.status is GoalStatus.UNCERTAIN and c99.stop_radius_m == 0.15


def test_stop_radius_keeps_a_margin_of_scaled_sigmas():
    # stop_sigma_scale k: hold at 0.15 only if the claim holds there with k sigma
    iso = (0.045 ** 2, 0.0, 0.045 ** 2)
    # k = 1: sigma 0.045 holds at 0.15 (the earlier rule)
    c1 = _claim(claim_rule='probability', confidence=0.99)
    c1.update(0.14, 0.0, iso, [])
    assert c1.status is GoalStatus.REACHED and c1.stop_radius_m == 0.15
    # k = 2: sigma 0.09 holds at 0.05 (0.9987) but not at 0.15 (0.9787): bisect to P = 0.99
    assert probability_within_m(0.05, 0.0, 0.0081, 0.0, 0.0081, 0.35) > 0.99
    assert probability_within_m(0.15, 0.0, 0.0081, 0.0, 0.0081, 0.35) < 0.99
    c2 = _claim(claim_rule='probability', confidence=0.99, stop_sigma_scale=2.0)
    c2.update(0.14, 0.0, iso, [])
    assert c2.status is GoalStatus.DRIVING and 0.05 < c2.stop_radius_m < 0.14
    assert probability_within_m(c2.stop_radius_m, 0.0, 0.0081, 0.0, 0.0081,
                                0.35) == pytest.approx(0.99, abs=1e-4)
    c2.update(c2.stop_radius_m - 0.005, 0.0, iso, [])
    assert c2.status is GoalStatus.REACHED
    # k = 2, sigma 0.06: k sigma holds nowhere (0.980 at 0.05), sigma itself does: go to 0.05
    wide = (0.0036, 0.0, 0.0036)
    c3 = _claim(claim_rule='probability', confidence=0.99, stop_sigma_scale=2.0)
    c3.update(0.14, 0.0, wide, [])
    assert c3.status is GoalStatus.DRIVING and c3.stop_radius_m == 0.05
    c3.update(0.049, 0.0, wide, [])
    assert c3.status is GoalStatus.REACHED
    # the radius rule: slack = 0.35 - k r95; sigma 0.04 (r95 0.098), k = 2: 0.154 -> 0.15;
    # sigma 0.06 (r95 0.147): 0.056; sigma 0.09 (r95 0.220): 0.35 - 2 r95 < 0.05 but
    # 0.35 - r95 = 0.13 >= 0.05: min_stop
    for sigma, want in ((0.04, 0.15), (0.06, 0.35 - 2 * radius95_m(0.0036, 0, 0.0036)),
                        (0.09, 0.05)):
        c = _claim(stop_sigma_scale=2.0)
        c.update(0.14, 0.0, (sigma ** 2, 0.0, sigma ** 2), [])
        assert c.stop_radius_m == pytest.approx(want, abs=1e-9)
    with pytest.raises(ValueError, match='stop_sigma_scale'):
        _claim(stop_sigma_scale=0.5)


def test_claim_stop_sigma_scale_is_validated():
    v = default_values()
    assert claim_config(v).stop_sigma_scale == 2.0   # the default (ours)
    for bad in (0.5, 10.5, math.nan):
        with pytest.raises(GuidanceError, match='claim_stop_sigma_scale'):
            claim_config({**v, 'claim_stop_sigma_scale': bad})


def test_relocalisation_detour_to_the_nearest_landmark_and_back():
    c = _claim()
    big = (0.04, 0.0, 0.04)   # r95 = 0.49 m
    lms = [(5.0, 0.0), (-3.0, 1.0), (0.5, 4.0)]
    assert c.update(0.1, 0.0, big, lms) == (-3.0, 1.0)   # nearest to the rover: 3.3 m
    assert c.status is GoalStatus.RELOCALISING and not c.holding
    assert c.update(-1.0, 0.5, big, lms) == (-3.0, 1.0)   # 2.06 m from it: still going
    assert c.update(-1.6, 0.6, big, lms) == (0.0, 0.0)    # 1.46 m: turn back to the goal
    assert c.status is GoalStatus.DRIVING
    # back at the goal, the one attempt used: uncertain if still too large, reached if not
    c.update(0.1, 0.0, big, lms)
    assert c.status is GoalStatus.UNCERTAIN
    c2 = _claim()
    c2.update(0.1, 0.0, big, lms)
    c2.update(-1.6, 0.6, big, lms)
    c2.update(0.05, 0.0, (1e-4, 0.0, 1e-4), lms)
    assert c2.status is GoalStatus.REACHED


def test_relocalisation_detour_times_out():
    c = _claim(relocalise_timeout_s=0.85)
    c.update(0.0, 0.0, (0.04, 0.0, 0.04), [(10.0, 0.0)])
    targets = [c.update(1.0, 0.0, (0.04, 0.0, 0.04), [(10.0, 0.0)]) for _ in range(10)]
    assert targets[8] == (10.0, 0.0) and targets[9] == (0.0, 0.0)   # 10 x 0.09 s >= 0.85 s


def test_stepper_publishes_the_status_and_steers_to_the_landmark():
    from rover_common.messages import Disturbance, Pose2D, RoughTerrain, SlamPose
    from rover_guidance.settings import default_values
    from rover_guidance.stepper import GuidanceStepper
    v = dict(default_values(), goal=[0.0, 0.0])
    st = GuidanceStepper(v)
    quiet, flat = Disturbance(0.0, 0.0), RoughTerrain(False, 0.0, 0.4)
    big = SlamPose(Pose2D(0.1, 0.0, 0.0), (0.04, 0.0, 0.0, 0.04, 0.0, 1e-4))
    out = st.step(NS, big, [(-3.0, 0.0)], quiet, flat)
    assert out.velocity.goal_status == GoalStatus.RELOCALISING and not out.velocity.hold
    assert out.velocity.v_x_mps < 0.0   # toward the landmark at (-3, 0)
    sure = SlamPose(Pose2D(0.1, 0.0, 0.0), (1e-4, 0.0, 0.0, 1e-4, 0.0, 1e-4))
    st2 = GuidanceStepper(v)
    out = st2.step(NS, sure, [(-3.0, 0.0)], quiet, flat)
    assert out.velocity.goal_status == GoalStatus.REACHED and out.velocity.hold


def test_velocity_codec_carries_the_goal_status():
    c = CODECS['velocity']
    for status in range(4):
        t, v = c.decode(c.encode(5, Velocity(0.01, -0.02, status)))
        assert (t, v) == (5, Velocity(0.01, -0.02, status))
    assert c.decode(c.encode(5, (0.01, 0.02)))[1] == Velocity(0.01, 0.02, 0)  # old 2-tuples
    with pytest.raises(BadMessage, match='goal status'):
        c.decode(c.encode(5, (0.0, 0.0, 7)))
    with pytest.raises(BadMessage, match='goal status'):
        c.decode(c.encode(5, (0.0, 0.0, 1.5)))


# ----------------------------------------------------------------------------- run end

def test_no_progress_ends_the_run_after_n_seconds():
    end = RunEnd(1000.0, DT, no_progress_s=10.0)
    reasons = [end.update(round(k * DT * NS), False, 1.0 - 0.001 * k) for k in range(200)]
    # 0.05 m of progress every 50 steps (4.5 s): never stalls
    assert set(reasons) == {None}
    end = RunEnd(1000.0, DT, no_progress_s=10.0)
    k = 0
    while end.update(round(k * DT * NS), False, 1.0 + 0.2 * math.sin(0.05 * k)) is None:
        k += 1
    # circling at 0.8-1.2 m: the best (0.8 at k = 94) ... the last progress is the best 0.05
    # below the one before, then 10 s: the run ends with its own reason
    assert end.kind == 'no_progress' and end.reason == 'no progress for 10 s'
    assert k * DT < 60.0
    # off (0), or no distance given (the launcher's old call): never
    end = RunEnd(5.0, DT, no_progress_s=0.0)
    assert [end.update(round(k * DT * NS), False, 1.0) for k in range(56)][-1] == 'duration'


def test_new_ground_is_progress_an_orbit_is_not():
    """A detour away from the goal onto new ground goes on; circling the same ground ends."""
    # 0.01 m per step straight away from the goal: a new 0.25 m square every 25 steps (2.25 s)
    end = RunEnd(1000.0, DT, no_progress_s=10.0)
    for k in range(500):
        x = 1.0 + 0.01 * k
        assert end.update(round(k * DT * NS), False, x, position=(x, 0.0)) is None
    # a circle of radius 0.3 m around (5, 5), 4 m from the goal at (1, 5): within the first lap
    # (126 steps) it has seen every square it will, the distance never improves: 10 s later
    # it ends
    end, k = RunEnd(1000.0, DT, no_progress_s=10.0), 0
    while True:
        a = 0.05 * k
        p = (5.0 + 0.3 * math.cos(a), 5.0 + 0.3 * math.sin(a))
        if end.update(round(k * DT * NS), False, math.hypot(p[0] - 1.0, p[1] - 5.0),
                      position=p) is not None:
            break
        k += 1
    assert end.kind == 'no_progress' and 10.0 < k * DT <= 126 * DT + 10.0 + DT


def test_relocalising_counts_as_progress_and_uncertain_has_its_own_end():
    end = RunEnd(1000.0, DT, no_progress_s=5.0)
    for k in range(200):   # a detour of 18 s away from the goal
        assert end.update(round(k * DT * NS), False, 1.0 + 0.01 * k, goal_status=2) is None
    end = RunEnd(1000.0, DT, settle_s=2.0)
    reason = None
    for k in range(40):
        reason = end.update(round(k * DT * NS), True, 0.1, goal_status=3, radius95_m=0.4321)
    assert reason == 'goal reached, uncertain (95 % radius 0.43 m)'
    assert end.kind == 'goal_uncertain'
    stamps = [round(k * DT * NS) for k in range(300)]
    assert longest_without_progress_s(stamps, [1.0] * 300) == pytest.approx(299 * DT)
    assert longest_without_progress_s(stamps, [1.0] * 300,
                                      [k == 150 for k in range(300)]) == pytest.approx(149 * DT)


# ----------------------------------------------------------------------------- metrics

def _row(x, y, est, cov, *, hold=False, status=0):
    class S:
        x_m, y_m, psi_rad, v_mps, omega_radps = x, y, 0.0, 0.05, 0.0
    v = (0.0, 0.0, status) if hold else (0.05, 0.0, status)
    return make_row(t=0.0, state=S, est=est, z_t1_hat=0.0, z_r1_hat=0.0, detected=False,
                    setpoint=(x, y, 0.0), velocity=v, thrust=(0.0, 0.0), landmarks=0,
                    est_cov=cov)


def test_position_nees_and_calibration_band_closed_forms():
    r = _row(1.0, 2.0, (1.1, 1.8, 0.0), (0.01, 0.0, 0.0, 0.04, 0.0, 1e-4))
    assert metrics.position_nees(r) == pytest.approx(0.1 ** 2 / 0.01 + 0.2 ** 2 / 0.04)
    cov = np.array([[0.02, 0.005], [0.005, 0.03]])
    e = np.array([0.05, -0.1])
    r = _row(0.0, 0.0, (0.05, -0.1, 0.0), (0.02, 0.005, 0.0, 0.03, 0.0, 1e-4))
    assert metrics.position_nees(r) == pytest.approx(e @ np.linalg.solve(cov, e))
    assert metrics.calibration_band(200) == pytest.approx(
        (binom.ppf(0.025, 200, 0.95) / 200, binom.ppf(0.975, 200, 0.95) / 200))
    # the chi2_2 95 % ellipse holds 95 % of Gaussian draws (binomial bound, 4000 draws)
    rng = np.random.default_rng(1)
    pts = rng.multivariate_normal([0.0, 0.0], cov, size=4000)
    inside = np.mean([metrics.position_nees(_row(0.0, 0.0, (a, b, 0.0),
                                                 (0.02, 0.005, 0.0, 0.03, 0.0, 1e-4)))
                      <= metrics.CHI2_2_95 for a, b in pts])
    assert abs(inside - 0.95) < 4 * math.sqrt(0.95 * 0.05 / 4000)


# ----------------------------------------------------------------------------- worlds

def test_long_and_goalside_worlds_respect_their_documented_ranges():
    for i in range(60):
        s = worlds.generate_world(7, i, 'long')
        (sx, sy, _), (gx, gy) = s.start, s.goal
        d = math.hypot(gx - sx, gy - sy)
        assert 12.0 - 1e-3 <= d <= 20.0 + 1e-3 and 4 <= len(s.landmarks) <= 10
        ux, uy = (gx - sx) / d, (gy - sy) / d
        for lx, ly in s.landmarks:   # along the route only: from -1 m to the reach (<= D)
            along = (lx - sx) * ux + (ly - sy) * uy
            assert -1.0 - 1e-3 <= along <= d + 1e-3
        g = worlds.generate_world(7, i, 'goalside')
        gx, gy = g.goal
        gaps = [math.hypot(gx - r.x_m, gy - r.y_m) - r.radius_m for r in g.rough_regions]
        assert 0.3 - 1e-3 <= min(gaps) <= 0.7 + 1e-3   # a disc edge 0.3-0.7 m before the goal
    assert worlds.generate_world(7, 3, 'long') == worlds.generate_world(7, 3, 'long')


def test_goalside_grid_geometry():
    grid = worlds.goalside_grid()
    assert len(grid) == 3 * 3 * (5 + 2)
    for s in grid:
        gx, gy = s.goal
        for r in s.rough_regions:
            gap = math.hypot(gx - r.x_m, gy - r.y_m) - r.radius_m
            assert min(abs(gap - g) for g in worlds.GOALSIDE_GAPS_M) < 1e-3
            assert abs(r.y_m - gy) <= r.radius_m + 1.2   # on the line or off it by <= 1 radius


# ----------------------------------------------------------------------------- campaign

# Seed 580: its six worlds run 1450 s simulated in all, 35 s of CPU (seed 17's took about 50 s),
# none of them a re-localising long traverse (those run 700-900 s simulated).
NEW_PROFILES_SEED = 580


@pytest.fixture(scope='module')
def new_profiles(tmp_path_factory):
    rows = []
    for prof, n in (('goalside', 4), ('long', 2)):
        out = tmp_path_factory.mktemp(prof)
        assert campaign.main(['--n', str(n), '--seed', str(NEW_PROFILES_SEED), '--worlds', prof,
                              '--jobs', '2', '--no-progress', '--out', str(out)]) == 0
        rows += [json.loads(line) for line in (out / 'results.jsonl').read_text().splitlines()]
    return rows


def test_new_profiles_mini_campaign(new_profiles):
    rows = new_profiles
    agg = campaign.aggregate(rows)
    fails = [(r['world_file'], r['worlds'], r['end_reason']) for r in rows if not r['success']]
    assert not fails
    assert agg['false_claims'] == 0 and agg['false_detections'] == 0
    lo, _ = metrics.calibration_band(len(rows))
    assert agg['calibration'] >= lo, [r['final_position_nees'] for r in rows]
    assert all(r['end_reason'] in ('goal', ) or r['end_reason'].startswith('goal reached, unc')
               for r in rows)
