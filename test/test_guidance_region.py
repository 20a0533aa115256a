"""Region hazards and goal capture (ours): hand values, finite differences, field geometry."""

from __future__ import annotations

import math

import pytest

from rover_guidance.config import AvoidanceMode, Circulation, GuidanceError
from rover_guidance.fields import lookahead_factor, lookahead_offset, sigmoid_gain
from rover_guidance.goal_capture import (
    goal_capture,
    line_of_sight_weight,
    segment_distance,
    smoothstep,
)
from rover_guidance.guidance import PotentialGuidance
from rover_guidance.hazards import (
    Hazard,
    HazardPoint,
    circulation_weight,
    goal_side,
    region_gradient,
    region_nearest,
    region_potential,
)
from rover_guidance.settings import default_config

H = 1e-6
R = 0.3  # hazard_distance_r_m
F05 = sigmoid_gain(0.5, gamma=2.5, z_bar=0.4)  # 1 / (1 + e^-0.25) = 0.562177


def _fd(fun, x, y, h=H):
    return (fun(x + h, y) - fun(x - h, y)) / (2 * h), (fun(x, y + h) - fun(x, y - h)) / (2 * h)


def _cfg(**kw):
    base = dict(goal_x_m=10.0, goal_y_m=0.0)
    base.update(kw)
    return default_config(**base)


def _quiet(g, x, y, psi=0.0):
    return g.step(x_m=x, y_m=y, psi_rad=psi, landmarks_xy=[], z_t1_hat=0.0, detected=False)


def _detect(g, x, y, psi=0.0, z=-0.5):  # z < 0: resisting forward motion
    return g.step(x_m=x, y_m=y, psi_rad=psi, landmarks_xy=[], z_t1_hat=z, detected=True)


# -- the region potential -----------------------------------------------------------------
POINTS = [HazardPoint(0.0, 0.0, 0.6), HazardPoint(0.4, 0.1, 0.8), HazardPoint(0.2, -0.5, 0.7)]


def test_region_potential_hand_value_is_the_dominating_point():
    # at (1, 0): distances 1, hypot(0.6, 0.1), hypot(0.8, 0.5); exponents -(d - r)/(0.6 f)
    d = [1.0, math.hypot(0.6, 0.1), math.hypot(0.8, 0.5)]
    e = [-(d[0] - 0.1) / 0.36, -(d[1] - 0.1) / 0.48, -(d[2] - 0.1) / 0.42]
    assert region_nearest(1.0, 0.0, POINTS, l_r=0.6, inflation_m=0.1) == 1
    assert region_potential(1.0, 0.0, POINTS, c_r=0.3, l_r=0.6, inflation_m=0.1) == pytest.approx(
        0.3 * math.exp(max(e)), rel=1e-12
    )
    # equal f: the nearest point dominates, whatever the inflation
    same = [p._replace(f=0.7) for p in POINTS]
    for infl in (0.0, 0.25):
        assert region_nearest(0.3, -0.9, same, l_r=0.6, inflation_m=infl) == 2
    # a point with a larger f reaches further: it can dominate though it is further away
    pts = [HazardPoint(0.0, 0.0, 0.3), HazardPoint(1.2, 0.0, 1.0)]
    assert region_nearest(-0.5, 0.0, pts, l_r=0.6, inflation_m=0.0) == 0  # 0.5/0.18 < 1.7/0.6
    assert region_nearest(0.55, 0.0, pts, l_r=0.6, inflation_m=0.0) == 1  # 0.55/0.18 > 0.65/0.6
    assert region_potential(0.0, 0.0, [], c_r=0.3, l_r=0.6, inflation_m=0.0) == 0.0
    assert region_gradient(0.0, 0.0, [], c_r=0.3, l_r=0.6, inflation_m=0.0) == (0.0, 0.0)


@pytest.mark.parametrize('p', [(1.0, 0.0), (-0.7, 0.4), (0.3, -1.2), (1.5, 1.1), (0.05, 0.6)])
@pytest.mark.parametrize('inflation', [0.0, 0.2])
def test_region_gradient_matches_finite_differences(p, inflation):
    kw = dict(c_r=0.3, l_r=0.6, inflation_m=inflation)
    fx, fy = _fd(lambda x, y: region_potential(x, y, POINTS, **kw), *p)
    gx, gy = region_gradient(*p, POINTS, **kw)
    assert (gx, gy) == pytest.approx((fx, fy), abs=1e-8)
    # repulsive: the gradient points toward the dominating point (minus it pushes away)
    q = POINTS[region_nearest(*p, POINTS, l_r=0.6, inflation_m=inflation)]
    assert gx * (p[0] - q.x_m) + gy * (p[1] - q.y_m) < 0.0


# -- region growth --------------------------------------------------------------------------
def test_region_grows_along_the_detected_track_by_hand():
    g = PotentialGuidance(config=_cfg())
    _quiet(g, -0.1, 0.0)
    # 9 detected steps 0.02 m apart along +x: candidates x_k + R/f, spacing 0.05 m keeps
    # x = 0, 0.06, 0.12, 0.16 ... -> every third one (0.06 >= 0.05 > 0.04)
    for k in range(9):
        _detect(g, 0.02 * k, 0.0)
    (h,) = g.hazards
    xs = [round(p.x_m - R / F05, 12) for p in h.points]
    assert xs == pytest.approx([0.0, 0.06, 0.12])
    assert all(p.y_m == 0.0 and p.f == pytest.approx(F05) for p in h.points)
    assert g.hazard_points() == [(p.x_m, p.y_m) for p in h.points]
    assert _quiet(g, 0.0, 0.0).hazard_count == 1


def test_turning_in_place_while_detected_keeps_the_episode_direction():
    """The region lies ahead of where the rover entered.

    A rover turning on the spot must not surround itself with points (that would trap it).
    """
    g = PotentialGuidance(config=_cfg())
    for k in range(12):
        _detect(g, 1.0, 2.0, psi=0.3 * k)
    (h,) = g.hazards
    assert len(h.points) == 1
    assert (h.points[0].x_m, h.points[0].y_m) == pytest.approx((1.0 + R / F05, 2.0))


def test_flicker_continues_the_episode_a_gap_starts_a_new_one():
    g = PotentialGuidance(config=_cfg(hazard_episode_gap_s=0.9, dt_s=0.09))  # 10 steps
    _detect(g, 0.0, 0.0, psi=0.0)
    for _ in range(9):  # 9 quiet steps: shorter than the gap
        _quiet(g, 0.0, 0.0)
    _detect(g, 0.0, 0.3, psi=math.pi / 2)  # heading changed: still the first episode's +x
    (h,) = g.hazards
    assert [c for p in h.points for c in p[:2]] == pytest.approx([R / F05, 0.0, R / F05, 0.3])
    for _ in range(25):  # a gap of 10 steps ends the episode
        _quiet(g, -3.0, 0.6)  # (driving forward, away from the points)
    _detect(g, 0.0, 0.6, psi=math.pi / 2)  # new episode, same hazard (merge radius 0.8 m),
    assert len(g.hazards) == 1  # entered along +x (from (-3, 0.6) 1 s before)
    assert [h.points[-1].x_m, h.points[-1].y_m] == pytest.approx([R / F05, 0.6])
    _quiet(g, 5.0, 5.0)
    _detect(g, 5.0, 5.0)  # far from every point: a new hazard
    assert len(g.hazards) == 2 and len(g.hazard_points()) == 4


@pytest.mark.parametrize('z, expect_x', [(-0.5, R / F05), (0.5, -R / F05)])
def test_new_hazard_direction_from_the_sign_of_the_resistance(z, expect_x):
    """Eq. (12): z_t1 < 0 resists forward motion (region ahead), z_t1 > 0 backward (behind)."""
    g = PotentialGuidance(config=_cfg())
    _detect(g, 0.0, 0.0, psi=0.0, z=z)
    (p,) = g.hazards[0].points
    assert (p.x_m, p.y_m) == pytest.approx((expect_x, 0.0), abs=1e-12)


def test_known_hazard_direction_toward_its_nearest_point():
    g = PotentialGuidance(config=_cfg())
    _detect(g, 0.0, 0.0, psi=0.0)  # point at (R/f, 0)
    for _ in range(30):
        _quiet(g, 0.1, -0.5, psi=math.pi)  # standing (turning) before the onset
    _detect(g, 0.1, -0.5, psi=math.pi / 2, z=0.5)  # heading and z say otherwise
    a = math.atan2(0.5, R / F05 - 0.1)
    p = g.hazards[0].points[-1]
    assert len(g.hazards) == 1
    assert (p.x_m, p.y_m) == pytest.approx(
        (0.1 + R / F05 * math.cos(a), -0.5 + R / F05 * math.sin(a))
    )


def test_entry_direction_from_the_track_and_backing_out_while_detected():
    g = PotentialGuidance(
        config=_cfg(goal_x_m=0.0, goal_y_m=10.0, dt_s=0.1, hazard_episode_gap_s=1.0)
    )
    for k in range(10):  # 10 steps from (1, 1) to (1.18, 1.24)
        _quiet(g, 1.0 + 0.02 * k, 1.0 + 0.0267 * k, psi=-2.0)  # heading says nothing
    out = _detect(g, 1.2, 1.267, psi=-2.0)
    # track of 10 positions: oldest third k = 0..2 (mean k = 1), newest third k = 7..9 and
    # the onset (mean k = 8.5, y: (7 + 8 + 9) 0.0267 / 4 + 1.267 / 4 - 1): 7.5 steps apart
    ex, ey = 1.02, 1.0267
    nx, ny = (1.14 + 1.16 + 1.18 + 1.2) / 4, (1.1869 + 1.2136 + 1.2403 + 1.267) / 4
    a = math.atan2(ny - ey, nx - ex)
    (p,) = g.hazards[0].points
    assert (p.x_m, p.y_m) == pytest.approx(
        (1.2 + R / F05 * math.cos(a), 1.267 + R / F05 * math.sin(a))
    )
    # while detected: steering + the push of the episode's points along -(entry direction)
    gx, gy = region_gradient(1.2, 1.267, [p], c_r=0.3, l_r=0.6, inflation_m=0.0)
    push = math.hypot(gx, gy)
    d = math.hypot(1.2, 10.0 - 1.267)
    sx, sy = 0.06 * -1.2 / math.sqrt(d * d + 0.3), 0.06 * (10.0 - 1.267) / math.sqrt(d * d + 0.3)
    assert (out.v_x_mps, out.v_y_mps) == pytest.approx(
        (sx - push * math.cos(a), sy - push * math.sin(a)), abs=1e-12
    )


def test_spacing_and_point_bound():
    g = PotentialGuidance(config=_cfg(hazard_max_points=3))
    for k in range(20):
        _detect(g, 0.1 * k, 0.0)
    assert len(g.hazard_points()) == 3


def test_after_the_episode_the_whole_region_acts():
    cfg = _cfg(circulation_gain=0.0, goal_capture_radius_m=0.0)
    g = PotentialGuidance(config=cfg)
    g.hazards.append(Hazard(0.0, 0.0, 0.0, F05, 1, points=[HazardPoint(0.0, -0.45, F05)]))
    for k in range(12):
        _quiet(g, -0.24 + 0.02 * k, 0.0)
    _detect(g, 0.0, 0.0, psi=0.0)  # merges (0.45 m < 0.8 m); entered along +x
    assert g.hazards[0].points[-1] == pytest.approx(HazardPoint(R / F05, 0.0, F05))
    out = _quiet(g, 0.0, -0.2)  # the nearest point is now the old one below
    pts = g.hazards[0].points
    gx, gy = region_gradient(0.0, -0.2, pts, c_r=0.3, l_r=0.6, inflation_m=0.0)
    assert region_nearest(0.0, -0.2, pts, l_r=0.6, inflation_m=0.0) == 0
    sx, sy = 0.06 * 10.0 / math.sqrt(100.04 + 0.3), 0.06 * 0.2 / math.sqrt(100.04 + 0.3)
    assert (out.v_x_mps, out.v_y_mps) == pytest.approx((sx - gx, sy - gy), abs=1e-12)


# -- circulation ----------------------------------------------------------------------------
def test_circulation_weight_hand_values():
    assert circulation_weight(-1.0, 0.0, 1.0, 0.0) == pytest.approx(1.0)  # push away from goal
    assert circulation_weight(1.0, 0.0, 1.0, 0.0) == pytest.approx(0.0)  # push toward goal
    assert circulation_weight(0.0, 2.0, 3.0, 0.0) == pytest.approx(0.5)  # across
    assert circulation_weight(-1.0, 1.0, 1.0, 0.0) == pytest.approx(0.5 * (1 + math.sqrt(0.5)))
    assert circulation_weight(0.0, 0.0, 1.0, 0.0) == 0.5


def test_goal_side_hysteresis():
    # push along -x, goal along +x plus a little +y: CCW tangent of the push is (0, -1)
    assert goal_side(-1.0, 0.0, 1.0, 0.2, current=1) == 1  # |sin| 0.196 < 0.5: keep
    assert goal_side(-1.0, 0.0, 1.0, 0.2, current=-1) == -1
    assert goal_side(-1.0, 0.0, 1.0, 1.0, current=1) == -1  # goal at 45 deg left: CW wins
    assert goal_side(-1.0, 0.0, 1.0, -1.0, current=-1) == 1
    assert goal_side(0.0, 0.0, 1.0, 1.0, current=-1) == -1


def _region_by_the_goal(**kw):
    """Goal at (10, 0); points on a disc of radius 0.25 m around (9, 0).

    The points lie R/f ~ 0.45 m inside where the rover felt the region, so this stands for
    a rough disc of radius ~0.7 m whose edge is 0.3 m from the goal (the worlds' smallest
    clearance).
    """
    g = PotentialGuidance(config=_cfg(**kw))
    pts = [
        HazardPoint(9.0 + 0.25 * math.cos(a), 0.25 * math.sin(a), 0.7)
        for a in [2 * math.pi * i / 12 for i in range(12)]
    ] + [HazardPoint(9.0, 0.0, 0.7)]
    g.hazards.append(Hazard(8.4, 0.0, 0.0, 0.7, 1, points=pts))
    return g


def _streamline(g, x, y, steps=6000, dt=1.0):
    """Follow the commanded position (27)-(28) like an ideal tracker; returns the end point."""
    for _ in range(steps):
        out = _quiet(g, x, y)
        if out.goal_reached:
            return x, y, True
        x, y = out.x_c_m + (out.x_c_m - x) * (dt - 1.0), out.y_c_m + (out.y_c_m - y) * (dt - 1.0)
    return x, y, False


@pytest.mark.parametrize(
    'start',
    [
        (7.0, 0.0),
        (7.5, 0.3),
        (7.5, -0.3),
        (8.0, 1.2),
        (9.0, -1.3),
        (6.0, 0.05),
        (8.3, 0.0),
        (11.0, 0.5),
    ],
)
@pytest.mark.parametrize('axis_region', [False, True])
def test_no_local_minimum_next_to_a_hazard_by_the_goal(start, axis_region):
    g = _region_by_the_goal()
    if axis_region:  # the region of the control test below
        g.hazards[0].points = [
            HazardPoint(8.75, 0.0, 0.7),
            HazardPoint(9.0, 0.0, 0.7),
            HazardPoint(9.25, 0.0, 0.7),
        ]
    x, y, reached = _streamline(g, *start)
    assert reached, f'stalled at ({x:.3f}, {y:.3f}) from {start}'
    assert math.hypot(x - 10.0, y) <= g.config.goal_stop_radius_m


def test_pure_gradient_has_the_local_minimum():
    """Control: without circulation the same region traps a rover coming head-on."""
    g = PotentialGuidance(
        config=_cfg(circulation_gain=0.0, goal_capture_radius_m=0.0, approach_speed_floor_mps=0.0)
    )
    pts = [HazardPoint(8.75, 0.0, 0.7), HazardPoint(9.0, 0.0, 0.7), HazardPoint(9.25, 0.0, 0.7)]
    g.hazards.append(Hazard(8.4, 0.0, 0.0, 0.7, 1, points=pts))
    x, y, reached = _streamline(g, 7.0, 0.0)
    assert not reached and 7.0 < x < 8.0 and abs(y) < 1e-9
    out = _quiet(g, x, y)
    assert math.hypot(out.v_x_mps, out.v_y_mps) < 1e-3  # a zero of the field: stalled


def test_field_points_toward_the_goal_near_the_goal():
    g = _region_by_the_goal()
    for i in range(24):
        a = 2 * math.pi * i / 24
        for r in (0.2, 0.35, 0.5, 0.6):
            x, y = 10.0 + r * math.cos(a), r * math.sin(a)
            if min(math.hypot(x - p.x_m, y - p.y_m) for p in g.hazards[0].points) < 0.1:
                continue
            out = _quiet(g, x, y)
            assert out.v_x_mps * (10.0 - x) + out.v_y_mps * (0.0 - y) > 0.0, (x, y)
            g.goal_reached = False


def test_field_has_no_zero_around_the_region():
    g = _region_by_the_goal()
    for i in range(36):
        a = 2 * math.pi * i / 36
        for r in (0.7, 0.9, 1.2, 1.6, 2.0):
            x, y = 9.0 + r * math.cos(a), r * math.sin(a)
            if math.hypot(x - 10.0, y) <= g.config.goal_stop_radius_m:
                continue
            out = _quiet(g, x, y)
            assert math.hypot(out.v_x_mps, out.v_y_mps) > 0.01, (x, y)


# -- goal capture -----------------------------------------------------------------------------
def test_smoothstep_hand_values():
    assert smoothstep(-1.0) == 0.0 and smoothstep(2.0) == 1.0 and smoothstep(0.5) == 0.5
    assert smoothstep(0.25) == pytest.approx(3 / 16 - 2 / 64)


def test_goal_capture_hand_values():
    # goal along +x at d = 0.5 (inside radius 1): steering 0.05, size cap 2 (0.5 / 1) 0.05
    # hazard (-0.06, 0.08), size 0.1: halved to (-0.03, 0.04); along -0.03 -> raised to -0.025
    assert goal_capture(-0.06, 0.08, 0.5, 0.0, 0.05, radius_m=1.0) == pytest.approx((-0.025, 0.04))
    # size 0.5 -> scaled by 0.1 to (-0.03, 0.04), then as above
    assert goal_capture(-0.3, 0.4, 0.5, 0.0, 0.05, radius_m=1.0) == pytest.approx((-0.025, 0.04))
    # small and not opposing by more than half the steering: unchanged
    assert goal_capture(-0.01, 0.03, 0.5, 0.0, 0.05, radius_m=1.0) == (-0.01, 0.03)
    assert goal_capture(0.03, -0.02, 0.5, 0.0, 0.05, radius_m=1.0) == (0.03, -0.02)
    # half-way through the blend (d = 1.5, cap 2 x 0.05): 0.5 (-0.025, 0.08) + 0.5 (-0.3, 0.4)
    assert goal_capture(-0.3, 0.4, 1.5, 0.0, 0.05, radius_m=1.0) == pytest.approx((-0.1625, 0.24))
    # beyond twice the radius, or off, or no line of sight: unchanged
    assert goal_capture(-0.3, 0.4, 2.0, 0.0, 0.05, radius_m=1.0) == (-0.3, 0.4)
    assert goal_capture(-0.3, 0.4, 0.5, 0.0, 0.05, radius_m=0.0) == (-0.3, 0.4)
    assert goal_capture(-0.3, 0.4, 0.5, 0.0, 0.05, radius_m=1.0, weight=0.0) == (-0.3, 0.4)
    # any direction: goal along (0.6, 0.8); hazard straight against it, size 0.04 <= 0.05
    hx, hy = goal_capture(-0.024, -0.032, 0.3, 0.4, 0.05, radius_m=1.0)
    assert hx * 0.6 + hy * 0.8 == pytest.approx(-0.025)
    assert hx * 0.8 - hy * 0.6 == pytest.approx(0.0)


def test_segment_distance_and_line_of_sight_hand_values():
    assert segment_distance(1.0, 1.0, 0.0, 0.0, 2.0, 0.0) == pytest.approx(1.0)  # beside
    assert segment_distance(3.0, 1.0, 0.0, 0.0, 2.0, 0.0) == pytest.approx(math.sqrt(2.0))
    assert segment_distance(-3.0, 4.0, 0.0, 0.0, 2.0, 0.0) == pytest.approx(5.0)  # behind A
    assert segment_distance(1.0, 1.0, 0.5, 0.5, 0.5, 0.5) == pytest.approx(math.sqrt(0.5))
    # path (0, 0) -> (2, 0): the nearest point at 0.575 m, half-way in (0.45, 0.7)
    pts = [(1.0, 0.575), (1.0, -0.9)]
    assert line_of_sight_weight(0.0, 0.0, 2.0, 0.0, pts) == pytest.approx(0.5)
    assert line_of_sight_weight(0.0, 0.0, 2.0, 0.0, [(1.0, 0.8)]) == 1.0
    assert line_of_sight_weight(0.0, 0.0, 2.0, 0.0, [(1.0, 0.4)]) == 0.0
    assert line_of_sight_weight(0.0, 0.0, 2.0, 0.0, []) == 1.0


def test_line_of_sight_near_the_goal_blocks_only_a_cone():
    """Issue 17: a point 0.5 m before the goal uses 0.5 x (0.45, 0.7) = (0.225, 0.35) m."""
    pt = [(1.5, 0.0)]  # goal (2, 0)
    assert line_of_sight_weight(0.0, 0.0, 2.0, 0.0, pt) == 0.0   # straight through it
    assert line_of_sight_weight(3.0, 0.0, 2.0, 0.0, pt) == 1.0   # from beyond the goal
    assert line_of_sight_weight(2.0, 2.0, 2.0, 0.0, pt) == 1.0   # from the side: 0.5 m > 0.35
    # 30 deg off the goal->point direction: the path passes 0.5 sin 30 = 0.25 m from it
    c, s = math.cos(math.radians(30.0)), math.sin(math.radians(30.0))
    w = line_of_sight_weight(2.0 - 2.0 * c, 2.0 * s, 2.0, 0.0, pt)
    assert w == pytest.approx(smoothstep((0.25 - 0.225) / 0.125))
    # unscaled (goal_scale_m = 0, the rule before issue 17): every approach ends 0.5 m from it
    assert line_of_sight_weight(3.0, 0.0, 2.0, 0.0, pt, goal_scale_m=0.0) == pytest.approx(
        smoothstep((0.5 - 0.45) / 0.25))
    assert line_of_sight_weight(0.0, 0.0, 2.0, 0.0, [(2.0, 0.0)]) == 1.0  # a point on the goal


def test_hazard_point_by_the_goal_no_longer_holds_the_rover_off():
    """Issue 17's orbit: a point 0.5 m before the goal, the rover 0.3 m beyond it.

    Without the capture the point's push (f = 0.5: exp(-0.8 / 0.3) = 0.069 m/s) beats the
    steering there (0.06 x 0.3 / sqrt(0.39) = 0.029 m/s): the field's zero lies ~0.45 m
    beyond the goal, outside the tolerance. With the cone rule the capture holds and the
    field points to the goal.
    """
    g = PotentialGuidance(config=_cfg(circulation_gain=0.0))
    g.hazards.append(Hazard(9.0, 0.0, 0.0, 0.5, 1, points=[HazardPoint(9.5, 0.0, 0.5)]))
    out = _quiet(g, 10.3, 0.0)
    assert out.v_x_mps <= -0.5 * 0.06 * 0.3 / math.sqrt(0.39) + 1e-12   # toward the goal
    bare = PotentialGuidance(config=_cfg(circulation_gain=0.0, goal_capture_radius_m=0.0))
    bare.hazards.append(Hazard(9.0, 0.0, 0.0, 0.5, 1, points=[HazardPoint(9.5, 0.0, 0.5)]))
    assert _quiet(bare, 10.3, 0.0).v_x_mps > 0.0   # the plain field pushes it away


def test_goal_capture_needs_a_clear_path_to_the_goal():
    """A region between the rover and a near goal keeps its full field (it is skirted)."""
    g = PotentialGuidance(config=_cfg(circulation_gain=0.0))
    g.hazards.append(Hazard(9.0, 0.0, 0.0, 0.7, 1, points=[HazardPoint(9.4, 0.05, 0.7)]))
    out = _quiet(g, 9.0, 0.0)  # goal 1 m ahead, the point on the way
    gx, gy = region_gradient(9.0, 0.0, g.hazards[0].points, c_r=0.3, l_r=0.6, inflation_m=0.0)
    s = 0.06 / math.sqrt(1.3)
    assert (out.v_x_mps, out.v_y_mps) == pytest.approx((s - gx, -gy), abs=1e-12)
    assert out.v_x_mps < 0.0  # pushed back: no capture


def test_lookahead_offset_floor_hand_values():
    # printed: (v_x f, v_y f); floor raises the length along the same direction
    assert lookahead_offset(0.03, 0.04, 0.5, 0.5, floor_mps=0.0) == pytest.approx((0.015, 0.02))
    assert lookahead_offset(0.03, 0.04, 0.5, 0.5, floor_mps=0.05) == pytest.approx((0.03, 0.04))
    assert lookahead_offset(0.3, 0.4, 0.5, 0.5, floor_mps=0.05) == pytest.approx((0.15, 0.2))
    assert lookahead_offset(0.03, 0.04, 0.0, 0.0, floor_mps=0.05) == pytest.approx((0.03, 0.04))
    assert lookahead_offset(0.0, 0.0, 0.5, 0.5, floor_mps=0.05) == (0.0, 0.0)


@pytest.mark.parametrize('d', [0.2, 0.5, 0.9, 1.5])
def test_approach_speed_floor_in_the_last_metre(d):
    g = PotentialGuidance(config=_cfg(approach_speed_floor_mps=0.03))
    out = _quiet(g, 10.0 - d, 0.0)
    printed = 0.06 * d / math.sqrt(d * d + 0.3) * lookahead_factor(d)
    assert out.v_x_mps == pytest.approx(0.06 * d / math.sqrt(d * d + 0.3))
    assert out.x_c_m - (10.0 - d) == pytest.approx(max(printed, 0.03))
    assert out.y_c_m == 0.0
    if d <= 0.9:
        assert printed < 0.03  # the printed approach: 2.4 mm/s at 0.2 m from the goal


def test_stop_radius_holds_inside_the_tolerance():
    g = PotentialGuidance(config=_cfg(goal_tolerance_m=0.3, goal_stop_radius_m=0.15))
    assert not _quiet(g, 9.75, 0.0).goal_reached  # inside the tolerance, outside the stop
    out = _quiet(g, 9.86, 0.0)
    assert out.goal_reached and (out.v_x_mps, out.v_y_mps, out.v_c_mps) == (0.0, 0.0, 0.0)
    assert _quiet(g, 9.5, 0.0).goal_reached  # holds from then on
    with pytest.raises(GuidanceError, match='goal_stop_radius_m'):
        _cfg(goal_tolerance_m=0.3, goal_stop_radius_m=0.31)


def test_new_options_validation():
    for kw, match in (
        (dict(hazard_point_spacing_m=0.0), 'spacing'),
        (dict(hazard_inflation_m=-0.1), 'inflation'),
        (dict(approach_speed_floor_mps=float('nan')), 'floor'),
        (dict(hazard_max_points=0), 'max_points'),
        (dict(hazard_episode_gap_s=-1.0), 'gap'),
        (dict(circulation='fixed'), 'circulation'),
    ):
        with pytest.raises(GuidanceError, match=match):
            _cfg(**kw)


def test_hazard_points_in_every_mode():
    for mode in AvoidanceMode:
        g = PotentialGuidance(config=_cfg(mode=mode, goal_x_m=7.0, goal_y_m=4.0))
        assert g.hazard_points() == []
        _detect(g, 2.0, 3.0)
        _detect(g, 2.1, 3.0)
        pts = g.hazard_points()
        if mode is AvoidanceMode.PAPER:
            assert pts == [g.paper_centre]
        elif mode is AvoidanceMode.ORIGIN_FREE:
            assert pts == [g.hazards[0].centre]
        else:
            assert [c for p in pts for c in p] == pytest.approx(
                [2.0 + R / F05, 3.0, 2.1 + R / F05, 3.0]
            )


def test_fixed_circulation_keeps_the_onset_side():
    g = PotentialGuidance(config=_cfg(circulation=Circulation.FIXED))
    _detect(g, 0.0, 0.0, psi=0.3)  # hazard left of the goal line: side +1
    side = g.hazards[0].side
    for _ in range(15):
        _quiet(g, 0.0, 0.0)
    _quiet(g, 0.5, 2.0)  # far round the other side
    assert g.hazards[0].side == side == 1


def _two_hazards_astride(**kw):
    """Two hazards (parts of one region met in two episodes) either side of the goal line.

    With opposite onset sides: per-hazard circulations would cancel on the line.
    """
    g = PotentialGuidance(config=_cfg(**kw))
    g.hazards.append(Hazard(5.0, 0.5, 0.0, 0.6, 1, points=[HazardPoint(5.0, 0.5, 0.6)]))
    g.hazards.append(Hazard(5.0, -0.5, 0.0, 0.6, -1, points=[HazardPoint(5.0, -0.5, 0.6)]))
    return g


def test_one_circulation_for_hazards_astride_the_path():
    x, y, reached = _streamline(_two_hazards_astride(), 3.0, 0.0)
    assert reached, (x, y)


# -- hazards that form one obstacle (issue 17: goalside world 162 of seed 11) ---------------
def _gap_axis_back_push(w_m, f=0.5, c_r=0.3, l_r=0.6):
    """Largest push against the goal, on the axis of the gap between two points w apart.

    At s before the gap line each point is at rho = sqrt(s^2 + (w/2)^2); the lateral parts
    cancel, the parts along the axis add: 2 (C_r / (L_r f)) exp(-rho / (L_r f)) s / rho.
    """
    lr = l_r * f
    return max(2.0 * c_r / lr * math.exp(-math.hypot(s, w_m / 2) / lr) * s
               / math.hypot(s, w_m / 2) for s in [0.001 * k for k in range(1, 3000)])


def test_the_field_blocks_a_gap_narrower_than_the_cluster_gap():
    """The default 1.45 m: between points at f = 0.5 the push exceeds C_s = 0.06 up to 1.46 m."""
    gap = default_config(goal_x_m=10.0, goal_y_m=0.0).circulation_cluster_gap_m
    assert gap == 1.45
    assert _gap_axis_back_push(1.45) > 0.06 > _gap_axis_back_push(1.48)
    assert _gap_axis_back_push(1.45, f=1.0) > 0.06   # a stronger detection blocks wider gaps


def _pair(dx_m, **kw):
    """Two hazards, one point each at f = 0.5: (0, 0) and (dx, 0); goal (10, 0); side +1."""
    g = PotentialGuidance(config=_cfg(**kw))
    g.hazards.append(Hazard(-0.5, 0.0, 0.0, 0.5, 1, points=[HazardPoint(0.0, 0.0, 0.5)]))
    g.hazards.append(Hazard(dx_m - 0.5, 0.0, 0.0, 0.5, 1, points=[HazardPoint(dx_m, 0.0, 0.5)]))
    g._side = 1
    return g


def test_cluster_links_hazards_whose_points_come_within_the_gap():
    assert _pair(1.2).cluster(0) == [0, 1] and _pair(1.45).cluster(1) == [0, 1]
    assert _pair(1.5).cluster(0) == [0]
    assert _pair(1.2, circulation_cluster_gap_m=0.0).cluster(0) == [0]   # the earlier rule
    g = _pair(2.0)
    assert g.pair_gap_m(0, 1) == pytest.approx(2.0)
    g.hazards[1].points.append(HazardPoint(0.8, 0.6, 0.5))   # a new point: 1.0 m from (0, 0)
    assert g.pair_gap_m(1, 0) == pytest.approx(1.0) and g.cluster(0) == [0, 1]
    # links chain: a third hazard 1.4 m beyond the second joins the first's obstacle
    g.hazards.append(Hazard(2.0, 0.0, 0.0, 0.5, 1, points=[HazardPoint(2.2, 0.6, 0.5)]))
    assert g.cluster(0) == [0, 1, 2]


@pytest.mark.parametrize('dx, gap, flips, made, side', [
    (1.2, 1.45, 1, 1, 1),    # one obstacle, its one flip made (at the first disc): held
    (1.2, 1.45, 0, 0, 1),    # one obstacle, no flip allowed: held
    (1.2, 1.45, 1, 0, -1),   # one obstacle, its one flip still to make: flips
    (1.2, 0.0, 1, 1, -1),    # the earlier rule: every hazard alone, flips
    (1.6, 1.45, 1, 1, -1),   # 1.6 m apart: not one obstacle, flips
])
def test_the_side_flips_at_most_so_often_around_one_obstacle(dx, gap, flips, made, side):
    """At (0, 0.5), above the first point, the goal (10, 0) is along the CW tangent.

    Pushes (C_r / (L_r f) = 1): from (0, 0), exp(-0.5 / 0.3) = 0.188876 along +y; from
    (dx, 0) at rho = hypot(dx, 0.5), exp(-rho / 0.3) along (-dx, 0.5) / rho. For dx = 1.2
    the sum is p = (-0.012114, 0.193923); the goal direction (10, -0.5): sin phi =
    (-p_y 10 + p_x (-0.5)) / (|p| |g|) = -0.9937, |sin phi| >= 0.5: the goal-directed rule
    flips to -1 (CW, eastward). With the hazards one obstacle (1.2 m <= 1.45 m) whose flips
    (``made``, on the first hazard) reached circulation_cluster_flips, the side holds at +1
    (CCW, westward: the way the rover was going round).
    """
    g = _pair(dx, circulation_cluster_gap_m=gap, circulation_cluster_flips=flips)
    g.hazards[0].flips = made
    out = _quiet(g, 0.0, 0.5)
    assert g._side == side
    assert g.hazards[0].flips == made + (side == -1)   # a flip counts on the hardest pusher
    rho = math.hypot(dx, 0.5)
    px = -math.exp(-rho / 0.3) * dx / rho
    py = math.exp(-0.5 / 0.3) + math.exp(-rho / 0.3) * 0.5 / rho
    if dx == 1.2:
        assert (px, py) == pytest.approx((-0.012114, 0.193923), abs=1e-6)
    w = circulation_weight(px, py, 10.0, -0.5)
    k = side * w
    steer = 0.06 / math.sqrt(100.25 + 0.3)
    assert (out.v_x_mps, out.v_y_mps) == pytest.approx(
        (steer * 10.0 + px - k * py, -steer * 0.5 + py + k * px), abs=1e-9)
    assert (out.v_x_mps < 0.0) == (side == 1)   # held: westward, round the far end


def test_cluster_flips_validation():
    for bad in (-1, 1.5, True):
        with pytest.raises(GuidanceError, match='circulation_cluster_flips'):
            _cfg(circulation_cluster_flips=bad)
    with pytest.raises(GuidanceError, match='circulation_cluster_gap_m'):
        _cfg(circulation_cluster_gap_m=-0.1)


@pytest.mark.parametrize('dx, gap, flips, made, gain, side, k_expected', [
    (1.2, 1.45, 1, 1, 2.0, 1, 2.0),     # one obstacle, its one flip made: the side is held
    (1.2, 1.45, 1, 1, 2.0, -1, 0.0),    # held at -1: that tangent leads toward (1.2, 0): none
    (1.2, 1.45, 1, 1, 0.0, 1, 0.0),     # backout_circulation_gain 0: the earlier back-out
    (1.2, 1.45, 1, 0, 2.0, 1, 0.0),     # its flip still to make: not held, plain back-out
    (1.2, 0.0, 1, 1, 2.0, 1, 0.0),      # every hazard alone (the earlier cluster rule)
    (1.6, 1.45, 1, 1, 2.0, 1, 0.0),     # 1.6 m apart: not one obstacle
])
def test_backing_out_gets_the_held_sides_tangent(dx, gap, flips, made, gain, side, k_expected):
    """Detected at (0, 0.5), having entered the first hazard heading south (-pi/2).

    The episode's point (0, 0) at f = 0.5 pushes C_r / (L_r f) exp(-0.5 / (L_r f)) =
    exp(-0.5 / 0.3) = 0.188876 (C_r = 0.3, L_r = 0.6); the back-out B is that along the
    reverse of the entry, (0, 0.188876). Goal (10, 0): to_goal (10, -0.5), cos phi =
    -(B . g) / (|B| |g|) = 0.5 / 10.012492 = 0.049938, weight (1 + cos phi) / 2 = 0.524969.
    Held, the field is B + k side (-B_y, B_x), k = gain * weight: (-1.049938 * 0.188876,
    0.188876) for side +1 and gain 2, a direction D leading away from both points within
    1.45 m: D . (X - (0, 0)) = 0.5 |B| > 0, D . (X - (1.2, 0)) = (1.2 * 1.049938 + 0.5) |B|
    > 0. For side -1, D . (X - (1.2, 0)) = (-1.2 * 1.049938 + 0.5) |B| < 0 (toward the other
    hazard's point, 1.30 m away): B alone, as when not held.
    """
    g = _pair(dx, circulation_cluster_gap_m=gap, circulation_cluster_flips=flips,
              backout_circulation_gain=gain)
    g.hazards[0].flips = made
    g._side = side
    g._active = g.hazards[0]
    g._episode_points = [HazardPoint(0.0, 0.0, 0.5)]
    g._episode_psi = -0.5 * math.pi
    push = math.exp(-0.5 / 0.3)
    w = 0.5 * (1.0 + 0.5 / math.hypot(10.0, 0.5))
    assert w == pytest.approx(0.524969, abs=1e-6)
    k = k_expected * w
    hx, hy = g.hazard_field(0.0, 0.5, True)
    assert (hx, hy) == pytest.approx((-k * push, push), abs=1e-12)
    assert g._side == side and g.hazards[0].flips == made   # the back-out flips nothing


def test_backout_circulation_gain_validation():
    with pytest.raises(GuidanceError, match='backout_circulation_gain'):
        _cfg(backout_circulation_gain=-0.5)
    assert _cfg().backout_circulation_gain == 2.0
