"""Potential-field guidance (eqs. 21-28) and the moving repulsive potential (32-36)."""

from __future__ import annotations

import math

import pytest

from rover_guidance.config import AvoidanceMode, Circulation, GuidanceError, LookaheadNorm
from rover_guidance.fields import (
    heading_command,
    lookahead_factor,
    moving_centre_origin_free,
    moving_centre_paper,
    repulsive_gradient,
    repulsive_potential,
    sigmoid_gain,
    speed_command,
    steering_gradient,
    steering_potential,
)
from rover_guidance.guidance import PotentialGuidance
from rover_guidance.settings import default_config

H = 1e-6


def _fd(fun, x, y, h=H):
    return (fun(x + h, y) - fun(x - h, y)) / (2 * h), (fun(x, y + h) - fun(x, y - h)) / (2 * h)


@pytest.mark.parametrize('p', [(1.0, 3.0), (6.9, 4.05), (7.0, 4.0), (-2.0, 10.0), (7.3, 3.1)])
def test_steering_gradient_matches_finite_differences(p):
    gx, gy = steering_gradient(*p, 7.0, 4.0, c_s=0.06, l_s=0.3)
    nx, ny = _fd(lambda x, y: steering_potential(x, y, 7.0, 4.0, c_s=0.06, l_s=0.3), *p)
    assert gx == pytest.approx(nx, abs=1e-9) and gy == pytest.approx(ny, abs=1e-9)


def test_steering_potential_hand_values():
    # |X - X_d| = 5 (3-4-5): U = 0.06 sqrt(25 + 0.3) = 0.06 * 5.0299 = 0.301794
    assert steering_potential(4.0, 0.0, 7.0, 4.0, c_s=0.06, l_s=0.3) == pytest.approx(
        0.06 * math.sqrt(25.3)
    )
    # far from the goal the speed of -grad tends to C_s = 0.06 m/s
    gx, gy = steering_gradient(-993.0, 4.0, 7.0, 4.0, c_s=0.06, l_s=0.3)
    assert math.hypot(gx, gy) == pytest.approx(0.06, rel=1e-6)


@pytest.mark.parametrize('p', [(2.0, 2.5), (1.6, 1.95), (3.0, 1.0), (1.0, 1.9)])
def test_repulsive_gradient_matches_finite_differences(p):
    gx, gy = repulsive_gradient(*p, 1.6, 1.9, c_r=0.3, l_r=0.6)
    nx, ny = _fd(lambda x, y: repulsive_potential(x, y, 1.6, 1.9, c_r=0.3, l_r=0.6), *p)
    assert gx == pytest.approx(nx, rel=1e-6, abs=1e-10) and gy == pytest.approx(
        ny, rel=1e-6, abs=1e-10
    )
    # repulsive: -grad points away from the centre
    assert (-gx) * (p[0] - 1.6) + (-gy) * (p[1] - 1.9) > 0.0


def test_repulsive_hand_values_and_centre():
    # d = 0.6 = L_r: U = 0.3 e^-1 = 0.110364 ; |grad| = (C_r/L_r) e^-1 = 0.5 * 0.367879
    assert repulsive_potential(0.6, 0.0, 0.0, 0.0, c_r=0.3, l_r=0.6) == pytest.approx(0.3 / math.e)
    gx, gy = repulsive_gradient(0.6, 0.0, 0.0, 0.0, c_r=0.3, l_r=0.6)
    assert gx == pytest.approx(-0.5 / math.e) and gy == 0.0
    assert repulsive_gradient(1.0, 2.0, 1.0, 2.0, c_r=0.3, l_r=0.6) == (0.0, 0.0)


def test_sigmoid_hand_values():
    # eq. (34) with gamma = 2.5, z_bar = 0.4: f(0) = 1/(1 + e^(2.5*0.4)) = 1/(1 + e) = 0.268941
    assert sigmoid_gain(0.0, gamma=2.5, z_bar=0.4) == pytest.approx(
        1.0 / (1.0 + math.e), rel=1e-12
    )
    assert sigmoid_gain(0.0, gamma=2.5, z_bar=0.4) == pytest.approx(0.268941, rel=1e-5)
    assert sigmoid_gain(0.4, gamma=2.5, z_bar=0.4) == pytest.approx(0.5)
    assert sigmoid_gain(-0.4, gamma=2.5, z_bar=0.4) == pytest.approx(0.5)  # uses |z|
    # 0.5: 1/(1 + e^-0.25) = 0.562177
    assert sigmoid_gain(0.5, gamma=2.5, z_bar=0.4) == pytest.approx(0.562177, rel=1e-5)
    assert 0.0 < sigmoid_gain(1e6, gamma=2.5, z_bar=0.4) <= 1.0
    assert 0.0 < sigmoid_gain(0.0, gamma=1e4, z_bar=0.4) < 1e-300  # no overflow


def test_moving_centres_hand_values():
    f = 1.0 / (1.0 + math.e)  # 0.268941 (|z| = 0)
    # paper (32)-(33): ((2 + 0.3) / f, 3 / f) = (8.5520, 11.1548): far away from the rover
    cx, cy = moving_centre_paper(2.0, 3.0, 0.0, r_m=0.3, f=f)
    assert (cx, cy) == pytest.approx((2.3 * (1 + math.e), 3.0 * (1 + math.e)))
    assert (cx, cy) == pytest.approx((8.55198, 11.15485), rel=1e-5)
    # ours: X + (R/f) u_psi = (2, 3) + 1.11548 (0, 1) for psi = pi/2
    cx, cy = moving_centre_origin_free(2.0, 3.0, math.pi / 2, r_m=0.3, f=f)
    assert (cx, cy) == pytest.approx((2.0, 3.0 + 0.3 * (1 + math.e)), abs=1e-12)
    # both agree when the origin is at the rover (X = 0)
    assert moving_centre_paper(0.0, 0.0, 0.7, r_m=0.3, f=0.6) == pytest.approx(
        moving_centre_origin_free(0.0, 0.0, 0.7, r_m=0.3, f=0.6)
    )


def test_lookahead_factor_limit_at_goal():
    assert lookahead_factor(0.0) == 0.0
    assert lookahead_factor(1e-3) == pytest.approx(0.0, abs=1e-300)  # exp(-1000)
    assert lookahead_factor(0.05) == pytest.approx(math.exp(-20.0))
    assert lookahead_factor(1.0) == pytest.approx(1.0 / math.e)
    assert lookahead_factor(2.0) == pytest.approx(math.exp(-0.5))
    # monotone and continuous toward 0
    vals = [lookahead_factor(d) for d in (1e-4, 1e-2, 0.1, 0.5, 1.0, 10.0)]
    assert vals == sorted(vals)


def test_heading_and_speed_commands_four_quadrant():
    assert heading_command(-1.0, -1.0) == pytest.approx(
        -3 * math.pi / 4
    )  # atan(vy/vx) would be pi/4
    assert heading_command(-1.0, 1.0) == pytest.approx(3 * math.pi / 4)
    assert heading_command(1.0, -1.0) == pytest.approx(-math.pi / 4)
    assert heading_command(-2.0, 0.0) == pytest.approx(math.pi)
    assert speed_command(3.0, -4.0) == pytest.approx(5.0)


# The tests in this file check the point forms (eqs. 21-36, printed and origin-free) with the
# earlier goal handling; test_guidance_region.py covers the region hazards and goal capture.
EARLIER = dict(
    mode=AvoidanceMode.ORIGIN_FREE,
    circulation=Circulation.FIXED,
    goal_stop_radius_m=0.3,
    goal_capture_radius_m=0.0,
    approach_speed_floor_mps=0.0,
)


def _cfg(**kw):
    base = dict(goal_x_m=7.0, goal_y_m=4.0, **EARLIER)
    base.update(kw)
    if 'goal_tolerance_m' in kw and 'goal_stop_radius_m' not in kw:
        base['goal_stop_radius_m'] = kw['goal_tolerance_m']
    return default_config(**base)


def _total_potential(cfg, landmarks, hazards):
    def u(x, y):
        total = steering_potential(x, y, cfg.goal_x_m, cfg.goal_y_m, c_s=cfg.c_s, l_s=cfg.l_s)
        for lx, ly in landmarks:
            total += repulsive_potential(x, y, lx, ly, c_r=cfg.obstacle_c_r, l_r=cfg.obstacle_l_r)
        for (hx, hy), l_r in hazards:
            total += repulsive_potential(x, y, hx, hy, c_r=cfg.hazard_c_r, l_r=l_r)
        return total

    return u


def test_velocity_field_is_minus_gradient_and_heading_is_atan2():
    cfg = _cfg(obstacle_c_r=0.05)  # stronger obstacles so their part is visible
    g = PotentialGuidance(config=cfg)
    lms = [(8.2, 5.3), (7.4, 6.0)]
    # rover beyond the goal: the field points to the third quadrant
    cmd = g.step(x_m=8.0, y_m=5.0, psi_rad=0.0, landmarks_xy=lms, z_t1_hat=0.0, detected=False)
    nx, ny = _fd(_total_potential(cfg, lms, []), 8.0, 5.0)
    assert cmd.v_x_mps == pytest.approx(-nx, abs=1e-9) and cmd.v_y_mps == pytest.approx(
        -ny, abs=1e-9
    )
    assert cmd.v_x_mps < 0 and cmd.v_y_mps < 0
    assert cmd.psi_c_rad == pytest.approx(math.atan2(-ny, -nx), abs=1e-7)
    assert cmd.psi_c_rad < -math.pi / 2
    assert cmd.v_c_mps == pytest.approx(math.hypot(nx, ny), abs=1e-9)
    # eqs. (27)-(28), Euclidean distance: x_c = x + v_x exp(-1/|X - X_d|)
    fac = math.exp(-1.0 / math.hypot(1.0, 1.0))
    assert cmd.x_c_m == pytest.approx(8.0 + cmd.v_x_mps * fac) and cmd.y_c_m == pytest.approx(
        5.0 + cmd.v_y_mps * fac
    )


def test_per_axis_lookahead_as_printed():
    g = PotentialGuidance(config=_cfg(lookahead_norm=LookaheadNorm.PER_AXIS))
    cmd = g.step(x_m=5.0, y_m=3.5, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.0, detected=False)
    assert cmd.x_c_m == pytest.approx(5.0 + cmd.v_x_mps * math.exp(-1.0 / 2.0))
    assert cmd.y_c_m == pytest.approx(3.5 + cmd.v_y_mps * math.exp(-1.0 / 0.5))


def test_goal_tolerance():
    g = PotentialGuidance(config=_cfg(goal_tolerance_m=0.3))
    out = g.step(
        x_m=7.0 - 0.31, y_m=4.0, psi_rad=0.2, landmarks_xy=[], z_t1_hat=0.0, detected=False
    )
    assert not out.goal_reached and out.v_c_mps > 0.0
    out = g.step(
        x_m=7.0 - 0.29, y_m=4.0, psi_rad=0.2, landmarks_xy=[], z_t1_hat=0.0, detected=False
    )
    assert out.goal_reached
    assert (out.x_c_m, out.y_c_m, out.psi_c_rad, out.v_c_mps) == (7.0 - 0.29, 4.0, 0.2, 0.0)
    # near the goal (outside the tolerance) the look-ahead nearly vanishes: |x_c - x| << |v|
    g2 = PotentialGuidance(config=_cfg(goal_tolerance_m=0.01))
    out = g2.step(x_m=7.05, y_m=4.0, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.0, detected=False)
    assert abs(out.x_c_m - 7.05) == pytest.approx(abs(out.v_x_mps) * math.exp(-20.0))


def _detect_sequence(g, pose, shift=(0.0, 0.0), steps=3, z=0.5):
    x, y, psi = pose
    out = None
    for _ in range(steps):
        out = g.step(
            x_m=x + shift[0],
            y_m=y + shift[1],
            psi_rad=psi,
            landmarks_xy=[(1.6 + shift[0], 1.9 + shift[1]), (2.6 + shift[0], 4.6 + shift[1])],
            z_t1_hat=z,
            detected=True,
        )
    return out


@pytest.mark.parametrize('shift', [(-2.0, -3.0), (10.0, -4.0), (-50.0, 25.0)])
def test_paper_centre_depends_on_origin_origin_free_does_not(shift):
    """Translating the whole world: PAPER centre does not move with it; ORIGIN_FREE does."""
    pose = (2.0, 3.2, 0.1)
    f = sigmoid_gain(0.5, gamma=2.5, z_bar=0.4)  # 0.562177
    for mode in (AvoidanceMode.PAPER, AvoidanceMode.ORIGIN_FREE):
        a = PotentialGuidance(config=_cfg(mode=mode))
        b = PotentialGuidance(
            config=_cfg(
                mode=mode,
                goal_x_m=7.0 + shift[0],
                goal_y_m=4.0 + shift[1],
                hazard_initial_x_m=100.0 + shift[0],
                hazard_initial_y_m=100.0 + shift[1],
            )
        )
        ca, cb = _detect_sequence(a, pose), _detect_sequence(b, pose, shift)
        if mode is AvoidanceMode.PAPER:
            # hand value of eqs. (32)-(33) in the original frame
            exp_a = ((2.0 + 0.3 * math.cos(0.1)) / f, (3.2 + 0.3 * math.sin(0.1)) / f)
            assert a.paper_centre == pytest.approx(exp_a)
            assert a.paper_f == pytest.approx(f)
            moved = (b.paper_centre[0] - a.paper_centre[0], b.paper_centre[1] - a.paper_centre[1])
            # the centre moves by shift / f, not by shift
            assert moved == pytest.approx((shift[0] / f, shift[1] / f))
            assert math.hypot(moved[0] - shift[0], moved[1] - shift[1]) > 1.0
            # the rover-to-centre distance (what the repulsion sees) depends on the origin
            da = math.hypot(a.paper_centre[0] - pose[0], a.paper_centre[1] - pose[1])
            db = math.hypot(
                b.paper_centre[0] - pose[0] - shift[0], b.paper_centre[1] - pose[1] - shift[1]
            )
            assert abs(da - db) > 1.0
            if shift == (-2.0, -3.0):
                # origin moved next to the rover: the printed centre lands 0.57 m from it
                # (instead of 3.3 m away) and the commanded field changes markedly
                assert db == pytest.approx(
                    math.hypot(
                        0.3 * math.cos(0.1) / f - 0.0, (0.2 + 0.3 * math.sin(0.1)) / f - 0.2
                    ),
                    rel=1e-9,
                )
                assert math.hypot(ca.v_x_mps - cb.v_x_mps, ca.v_y_mps - cb.v_y_mps) > 0.05
        else:
            ha, hb = a.hazards[0].centre, b.hazards[0].centre
            exp_a = (2.0 + 0.3 / f * math.cos(0.1), 3.2 + 0.3 / f * math.sin(0.1))
            assert ha == pytest.approx(exp_a)
            assert (hb[0] - ha[0], hb[1] - ha[1]) == pytest.approx(shift, abs=1e-9)
            # the whole command is translation-equivariant
            assert (cb.v_x_mps, cb.v_y_mps, cb.psi_c_rad) == pytest.approx(
                (ca.v_x_mps, ca.v_y_mps, ca.psi_c_rad), abs=1e-12
            )
            assert (cb.x_c_m - ca.x_c_m, cb.y_c_m - ca.y_c_m) == pytest.approx(shift, abs=1e-9)


def test_paper_mode_field_is_minus_gradient_with_l_r_times_f():
    cfg = _cfg(mode=AvoidanceMode.PAPER)
    g = PotentialGuidance(config=cfg)
    # before any detection the paper potential sits at the initial [100, 100] and is inactive
    out = g.step(x_m=0.5, y_m=0.4, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.0, detected=False)
    nx, ny = _fd(_total_potential(cfg, [], []), 0.5, 0.4)
    assert (out.v_x_mps, out.v_y_mps) == pytest.approx((-nx, -ny), abs=1e-9)
    assert g.paper_centre == (100.0, 100.0)
    # detection at a pose close to the origin so the printed centre is near the rover
    out = g.step(x_m=0.5, y_m=0.4, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.6, detected=True)
    f = sigmoid_gain(0.6, gamma=2.5, z_bar=0.4)  # 1/(1 + e^-0.5) = 0.622459
    assert f == pytest.approx(0.622459, rel=1e-5)
    centre = ((0.5 + 0.3) / f, 0.4 / f)
    assert g.paper_centre == pytest.approx(centre)
    nx, ny = _fd(_total_potential(cfg, [], [(centre, 0.6 * f)]), 0.5, 0.4)
    assert (out.v_x_mps, out.v_y_mps) == pytest.approx((-nx, -ny), abs=1e-8)


def test_origin_free_field_gradient_plus_circulation():
    pose = (2.0, 3.2, 0.1)
    plain = PotentialGuidance(config=_cfg(circulation_gain=0.0))
    circ = PotentialGuidance(config=_cfg(circulation_gain=1.0))
    lms_free = []
    for g in (plain, circ):
        g.step(
            x_m=pose[0],
            y_m=pose[1],
            psi_rad=pose[2],
            landmarks_xy=lms_free,
            z_t1_hat=0.5,
            detected=True,
        )
    h = plain.hazards[0]
    f = sigmoid_gain(0.5, gamma=2.5, z_bar=0.4)
    assert h.f == pytest.approx(f)
    # evaluate at a point beside the hazard
    p = (h.centre[0] - 0.2, h.centre[1] + 0.3)
    a = plain.step(
        x_m=p[0], y_m=p[1], psi_rad=0.0, landmarks_xy=lms_free, z_t1_hat=0.0, detected=False
    )
    b = circ.step(
        x_m=p[0], y_m=p[1], psi_rad=0.0, landmarks_xy=lms_free, z_t1_hat=0.0, detected=False
    )
    nx, ny = _fd(_total_potential(plain.config, [], [(h.centre, 0.6 * f)]), *p)
    assert (a.v_x_mps, a.v_y_mps) == pytest.approx((-nx, -ny), abs=1e-8)
    # circulation adds the repulsive gradient rotated by 90 deg: orthogonal to it, same length
    rgx, rgy = repulsive_gradient(*p, *h.centre, c_r=0.3, l_r=0.6 * f)
    dvx, dvy = b.v_x_mps - a.v_x_mps, b.v_y_mps - a.v_y_mps
    assert dvx * rgx + dvy * rgy == pytest.approx(0.0, abs=1e-12)
    assert math.hypot(dvx, dvy) == pytest.approx(math.hypot(rgx, rgy), rel=1e-9)
    # the hazard stays mapped after the episode ends and does not move
    assert circ.hazards[0].centre == pytest.approx(h.centre) and b.hazard_count == 1


def test_origin_free_keeps_the_largest_f_of_the_episode():
    g = PotentialGuidance(config=_cfg())
    for z in (0.45, 0.9, 0.5):
        g.step(x_m=2.0, y_m=3.2, psi_rad=0.0, landmarks_xy=[], z_t1_hat=z, detected=True)
    f_max = sigmoid_gain(0.9, gamma=2.5, z_bar=0.4)  # 1/(1 + e^-1.25) = 0.777300
    assert g.hazards[0].f == pytest.approx(f_max) and f_max == pytest.approx(0.777300, rel=1e-5)
    assert g.hazards[0].centre == pytest.approx((2.0 + 0.3 / f_max, 3.2))
    assert len(g.hazards) == 1


def test_reverse_while_detected_keeps_rear_toward_field():
    g = PotentialGuidance(config=_cfg(goal_x_m=0.0, goal_y_m=0.0))
    # goal straight behind (field direction pi), heading 0, detection on -> back out, psi_c ~ 0
    out = g.step(x_m=5.0, y_m=0.0, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.0, detected=True)
    assert abs(math.remainder(out.psi_c_rad, 2 * math.pi)) < 0.3
    assert out.x_c_m < 5.0  # the position command lies behind: the rover reverses
    g2 = PotentialGuidance(config=_cfg(goal_x_m=0.0, goal_y_m=0.0, reverse_while_detected=False))
    out = g2.step(x_m=5.0, y_m=0.0, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.0, detected=True)
    assert abs(out.psi_c_rad) > math.pi - 0.3


def test_max_speed_cap():
    g = PotentialGuidance(config=_cfg(max_speed_mps=0.01))
    out = g.step(x_m=1.0, y_m=3.0, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.0, detected=False)
    assert out.v_c_mps == pytest.approx(0.01)


def test_guidance_config_validation():
    with pytest.raises(GuidanceError, match='c_s'):
        default_config(c_s=0.0)
    with pytest.raises(GuidanceError, match='goal_x_m'):
        default_config(goal_x_m=float('nan'))
    with pytest.raises(GuidanceError, match='default_side'):
        default_config(default_side=0)
    with pytest.raises(GuidanceError):
        PotentialGuidance(config=default_config()).step(
            x_m=float('inf'), y_m=0.0, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.0, detected=False
        )


@pytest.mark.parametrize('heading, side', [(0.3, 1), (-0.3, -1)])
def test_side_choice_deviates_away_from_the_goal_line(heading, side):
    # goal straight along +x; heading left of it (psi > 0) puts the hazard left of the goal
    # line -> deviate right (side +1), and vice versa
    g = PotentialGuidance(config=_cfg(goal_x_m=10.0, goal_y_m=0.0))
    g.step(x_m=0.0, y_m=0.0, psi_rad=heading, landmarks_xy=[], z_t1_hat=0.5, detected=True)
    assert g.hazards[0].side == side


@pytest.mark.parametrize('default_side', [1, -1])
def test_circulation_deviates_to_the_documented_side_for_a_hazard_dead_ahead(default_side):
    g = PotentialGuidance(config=_cfg(goal_x_m=10.0, goal_y_m=0.0, default_side=default_side))
    out = g.step(x_m=0.0, y_m=0.0, psi_rad=0.0, landmarks_xy=[], z_t1_hat=0.5, detected=True)
    assert g.hazards[0].side == default_side
    # steering and radial push are along x; only the circulation has a y part:
    # +1 = deviate right (toward -y), -1 = left (+y). Its size equals the radial push.
    f = sigmoid_gain(0.5, gamma=2.5, z_bar=0.4)
    d = 0.3 / f
    push = 0.3 / (0.6 * f) * math.exp(-d / (0.6 * f))
    assert out.v_y_mps == pytest.approx(-default_side * push, rel=1e-9)


# -- the stepper (one step of the graph's potential_guidance) -------------------------------
def test_stepper_outputs_the_core_command_and_keeps_hazards_on_reconfigure() -> None:
    """Setpoint, velocity and hazards are the core's; a live change keeps the hazard map."""
    from rover_common.messages import Disturbance, Pose2D, RoughTerrain
    from rover_guidance.settings import build_guidance, default_values
    from rover_guidance.stepper import build_guidance_stepper

    values = default_values()
    stepper = build_guidance_stepper(values)
    core = build_guidance(values)
    lms = ((2.0, 3.5), (4.0, 4.5))
    for k in range(6):
        detected = 2 <= k <= 4
        pose = Pose2D(1.0 + 0.05 * k, 3.0, 0.2)
        out = stepper.step(k * 90_000_000, pose, lms, Disturbance(0.6 if detected else 0.0, 0.0),
                           RoughTerrain(detected, 0.6 if detected else 0.0, 0.4))
        cmd = core.step(x_m=pose.x_m, y_m=pose.y_m, psi_rad=0.2, landmarks_xy=lms,
                        z_t1_hat=0.6 if detected else 0.0, detected=detected)
        assert out.setpoint == (cmd.x_c_m, cmd.y_c_m, cmd.psi_c_rad)
        assert out.velocity == (cmd.v_x_mps, cmd.v_y_mps, 0) and not out.velocity.hold
        assert out.hazards == tuple(core.hazard_points())
    assert out.hazards
    stepper.reconfigure({**values, 'c_s': 0.1})
    assert stepper.guidance.config.c_s == 0.1 and stepper.guidance.hazard_points() == list(
        out.hazards)
    with pytest.raises(GuidanceError, match='not after the previous'):
        stepper.step(0, pose, lms, Disturbance(0.0, 0.0), RoughTerrain(False, 0.0, 0.4))
    with pytest.raises(GuidanceError, match="avoidance_mode must be one of 'paper'"):
        build_guidance_stepper({**values, 'avoidance_mode': 'zigzag'})
