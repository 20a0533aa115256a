"""Terrain (eqs. 3-6, 44-45), crawler dynamics (eqs. 1-2) and the range/bearing sensor (39-40).

Every expected value is derived by hand (in the comments), by finite differences, by a
closed form, or by a statistical bound -- never by re-running the code under test.
"""
from __future__ import annotations

import dataclasses
import math

import numpy as np
import pytest
import scipy.stats

from rover_common.angles import wrap_angle
from rover_sim.dynamics import (CrawlerDynamics, DynamicsError, OdometryNoise, RoverState,
                                TrackInputs, drive_force, forward_acceleration, measure_odometry,
                                slip_ratio, thrusts_from_force_moment, yaw_acceleration)
from rover_sim.sensor import RangeBearingSensor, SensorConfig, SensorError, range_bearing
from rover_sim.terrain import (ResistanceField, RoughRegion, TerrainError,
                               bulldozing_resistance, compaction_resistance, friction_resistance,
                               nominal_resistance, rough_indicator)
from rover_sim.settings import (SENSOR_SPECS, SIM_SPECS, default_rover_parameters,
                                default_values, regions_from_flat, sensor_config,
                                soil_parameters)

# ---------------------------------------------------------------------------------------
# Hand computation of R_x0 for the default soil (SIM_SPECS) and Table I rover:
#   m = 0.480 kg, g = 1.62 m/s^2, mu_x = 0.2, 2l = 0.150 m, n = 1,
#   k_c = 1400, k_phi = 820000, b_w = 0.03, u = 1, Q_a = 0.005 N
# friction   (4): R_f = 0.5 * 0.2 * 0.48 * 1.62                       = 0.07776 N
# compaction (5): m g / (2 l) = 0.7776 / 0.15 = 5.184 N/m
#                 (5.184)^((n+1)/n) = 5.184^2 = 26.873856
#                 (n+1) (k_c + b_w k_phi)^(1/n) = 2 * (1400 + 24600) = 52000
#                 R_c = 26.873856 / 52000                             = 5.1680492307...e-4 N
# bulldozing (6): R_h = 1 * 0.005                                     = 0.005 N
# R_x0 = 0.07776 + 0.00051680492307 + 0.005                          = 0.08327680492307 N
# ---------------------------------------------------------------------------------------
M = 0.480
HALF_L = 0.075
R_F = 0.07776
R_C = 26.873856 / 52000.0
R_H = 0.005
R_X0 = R_F + R_C + R_H  # 0.0832768049...
CENTRE = (2.15, 3.1917)
PAPER_DISC = {'radius_m': 0.5, 'strength_c_c': 1.5, 'sharpness_l_c': 40.0}  # Table II, NOTES


def _disc(x_m, y_m):
    return RoughRegion(x_m=x_m, y_m=y_m, **PAPER_DISC)


def _soil(**changes):
    """Return the default soil (SIM_SPECS) with ``changes``."""
    return dataclasses.replace(soil_parameters(default_values(SIM_SPECS)), **changes)


def _sensor_config(**changes):
    """Return the default sensor (SENSOR_SPECS) with ``changes``."""
    return dataclasses.replace(sensor_config(default_values(SENSOR_SPECS)), **changes)


def test_default_region_is_the_papers_disc():
    (region,) = regions_from_flat(default_values(SIM_SPECS)['rough_regions'])
    assert region == _disc(*CENTRE)


def _field(regions=()):
    return ResistanceField(nominal_resistance_n=R_X0, regions=list(regions))


def _paper_field():
    return _field([_disc(*CENTRE)])


# ================================= terrain ============================================

def test_resistance_pieces_against_hand_values():
    soil = _soil()
    assert friction_resistance(mu_x=0.2, mass_kg=M, gravity_mps2=1.62) == pytest.approx(
        0.07776, rel=1e-12)
    assert compaction_resistance(mass_kg=M, gravity_mps2=1.62, half_length_l_m=HALF_L,
                                 exponent_n=1.0, k_c=1400.0, k_phi=820000.0,
                                 b_w_m=0.03) == pytest.approx(5.1680492307692e-4, rel=1e-10)
    assert bulldozing_resistance(u=1.0, q_a_n=0.005) == pytest.approx(0.005, rel=1e-12)
    assert nominal_resistance(mass_kg=M, half_length_l_m=HALF_L, soil=soil) == pytest.approx(
        0.0832768049230769, rel=1e-10)


def test_compaction_with_exponent_two_hand_value():
    # n = 2: (5.184)^(3/2) / (3 * sqrt(26000)) = 11.80314 / (3 * 161.2452) = 0.0244000
    expected = 5.184 ** 1.5 / (3.0 * math.sqrt(26000.0))
    got = compaction_resistance(mass_kg=M, gravity_mps2=1.62, half_length_l_m=HALF_L,
                                exponent_n=2.0,
                                k_c=1400.0, k_phi=820000.0, b_w_m=0.03)
    assert got == pytest.approx(expected, rel=1e-12)
    assert got == pytest.approx(0.0244000, rel=1e-5)


def test_far_from_disc_is_ripple_only():
    f = _paper_field()
    # x = pi: sin^2(pi/2)/2 = 1/2 -> factor 1.5 ; x = 0: factor 1 ; x = pi/2: sin^2(pi/4)/2 = 1/4
    # (y = -20 puts the disc ~23 m away: its sigmoid is exp(-40*22.7) ~ 0)
    assert f.resistance(math.pi, -20.0) == pytest.approx(1.5 * R_X0, rel=1e-12)
    assert f.resistance(0.0, -20.0) == pytest.approx(1.0 * R_X0, rel=1e-12)
    assert f.resistance(math.pi / 2, -20.0) == pytest.approx(1.25 * R_X0, rel=1e-12)
    assert f.roughness(math.pi, -20.0) == pytest.approx(0.0, abs=1e-300)


def test_disc_centre_and_edge_hand_values():
    f = _paper_field()
    x, y = CENTRE
    ripple = math.sin(0.5 * x) ** 2 / 2.0          # sin(1.075)^2 / 2 = 0.879590^2 / 2 = 0.386839
    assert ripple == pytest.approx(0.386839, rel=1e-5)
    # centre: rho = 0 -> C_c / (1 + exp(40 * (0 - 0.5))) = 1.5 / (1 + e^-20) = 1.5 * (1 - 2.06e-9)
    at_centre = (1.0 + ripple + 1.5 / (1.0 + math.exp(-20.0))) * R_X0
    assert f.resistance(x, y) == pytest.approx(at_centre, rel=1e-12)
    assert f.resistance(x, y) == pytest.approx((1.0 + ripple + 1.5) * R_X0, rel=1e-8)
    # rho = radius exactly (point straight "above" the centre, same x so same ripple): C_c / 2
    assert f.resistance(x, y + 0.5) == pytest.approx((1.0 + ripple + 0.75) * R_X0, rel=1e-12)
    assert rough_indicator(x, y + 0.5, f.regions[0]) == pytest.approx(0.5, abs=1e-15)
    # 0.1 m outside: 1/(1 + e^4) = 0.0179862
    assert rough_indicator(x, y - 0.6, f.regions[0]) == pytest.approx(0.01798620996, rel=1e-9)


def _fd_grad(fun, x, y, h=1e-6):
    return ((fun(x + h, y) - fun(x - h, y)) / (2 * h), (fun(x, y + h) - fun(x, y - h)) / (2 * h))


@pytest.mark.parametrize('point', [
    (0.3, -5.0), (4.0, 1.0),                      # normal ground: only the ripple
    (2.15 + 0.5, 3.1917),                         # disc edge (steepest sigmoid)
    (2.15 + 0.5 / math.sqrt(2), 3.1917 - 0.5 / math.sqrt(2)),  # edge, diagonal
    (2.15 - 0.47, 3.1917 + 0.1),                  # just inside the edge
    (2.15 + 0.2, 3.1917 + 0.1),                   # inside
    (2.15, 3.1917 + 0.55),                        # just outside
])
def test_gradient_matches_central_differences(point):
    f = _field([_disc(2.15, 3.1917), RoughRegion(x_m=2.9, y_m=3.3, radius_m=0.3,
                                                 strength_c_c=0.7, sharpness_l_c=25.0)])
    gx, gy = f.gradient(*point)
    nx, ny = _fd_grad(f.resistance, *point)
    scale = max(1e-6, abs(nx), abs(ny))
    assert gx == pytest.approx(nx, abs=1e-6 * scale + 1e-12)
    assert gy == pytest.approx(ny, abs=1e-6 * scale + 1e-12)


def test_gradient_at_edge_hand_value():
    # At rho = r along +x: d/drho [C_c s] = -C_c L_c s(1-s) = -1.5 * 40 * 0.25 = -15 (per R_x0),
    # plus the ripple sin(x)/4 at x = 2.65.
    f = _paper_field()
    gx, gy = f.gradient(2.65, 3.1917)
    assert gx == pytest.approx((math.sin(2.65) / 4.0 - 15.0) * R_X0, rel=1e-12)
    assert gy == pytest.approx(0.0, abs=1e-15)


def test_multiple_regions_add():
    a = _disc(2.0, 3.0)
    b = RoughRegion(x_m=2.4, y_m=3.1, radius_m=0.4, strength_c_c=0.8, sharpness_l_c=30.0)
    both, only_a, only_b, none = _field([a, b]), _field([a]), _field([b]), _field([])
    for x, y in [(2.0, 3.0), (2.2, 3.05), (2.4, 3.1), (2.9, 2.6), (1.6, 3.3)]:
        expected = only_a.resistance(x, y) + only_b.resistance(x, y) - none.resistance(x, y)
        assert both.resistance(x, y) == pytest.approx(expected, rel=1e-13)
        assert both.roughness(x, y) == pytest.approx(
            rough_indicator(x, y, a) + rough_indicator(x, y, b), rel=1e-13)
        gb, ga, g0 = both.gradient(x, y), only_a.gradient(x, y), only_b.gradient(x, y)
        gn = none.gradient(x, y)
        assert gb[0] == pytest.approx(ga[0] + g0[0] - gn[0], rel=1e-12, abs=1e-15)
        assert gb[1] == pytest.approx(ga[1] + g0[1] - gn[1], rel=1e-12, abs=1e-15)


@pytest.mark.parametrize('kwargs, name', [
    ({'gravity_mps2': -1.62}, 'gravity_mps2'),
    ({'exponent_n': 0.0}, 'exponent_n'),
    ({'friction_coeff_mu_x': float('nan')}, 'friction_coeff_mu_x'),
])
def test_soil_rejects_bad_values(kwargs, name):
    with pytest.raises(TerrainError, match=name):
        _soil(**kwargs)


def test_region_and_field_reject_bad_values():
    with pytest.raises(TerrainError, match='radius_m'):
        RoughRegion(x_m=0.0, y_m=0.0, radius_m=0.0, strength_c_c=1.5, sharpness_l_c=40.0)
    with pytest.raises(TerrainError, match='nominal_resistance_n'):
        ResistanceField(nominal_resistance_n=-1.0, regions=[])


def _steady_disturbance_magnitude(resistance_n, slip):
    # Steady forward motion: (1 - a)(F1 + F2) = R_x  ->  F1 + F2 = R_x / (1 - a)
    # z_t1 = (-R_x - a (F1 + F2)) / m = -R_x / (m (1 - a))
    return resistance_n / (M * (1.0 - slip))


def test_threshold_separates_normal_ground_from_disc():
    """NOTES: |z_t1| on normal ground (incl. ripple max) < 0.4 with margin; in the disc > 0.4."""
    rover = default_rover_parameters()
    # Normal ground, ripple maximum (factor 1.5): 1.5 * 0.0832768 / (0.48 * 0.95) = 0.273937
    z_normal_max = _steady_disturbance_magnitude(1.5 * R_X0, rover.slip_nominal)
    assert z_normal_max == pytest.approx(0.273937, rel=1e-5)
    assert z_normal_max < 0.8 * 0.4           # at least 20 % margin below the threshold
    # Deep in the disc (factor >= 1 + C_c = 2.5, slip 0.25):
    #   2.5 * 0.0832768 / (0.48 * 0.75) = 0.578311
    z_rough_min = _steady_disturbance_magnitude(2.5 * R_X0, rover.slip_rough)
    assert z_rough_min == pytest.approx(0.578311, rel=1e-5)
    assert z_rough_min > 1.2 * 0.4

    # The same from the cores: true z_t1 of CrawlerDynamics at the steady thrust.
    field = _paper_field()
    dyn = CrawlerDynamics(rover=rover, field=field, substeps=9)
    worst_normal, worst_rough = 0.0, float('inf')
    for x in np.linspace(-1.0, 12.0, 131):           # covers full ripple periods (period 2 pi)
        for y in (0.0, 1.5, 6.0):                    # far from the disc (> 1.2 m)
            for psi in (-2.0, 0.0, 0.7, 3.0):
                st = RoverState(float(x), y, psi, 0.05, 0.0)
                a1, a2 = dyn.track_slips(st)
                f = field.resistance(st.x_m, st.y_m) / (2.0 - a1 - a2)
                worst_normal = max(worst_normal, abs(dyn.true_disturbance(st, TrackInputs(f, f))))
    for rho in np.linspace(0.0, 0.4, 9):
        for th in np.linspace(0.0, 2 * math.pi, 12, endpoint=False):
            for psi in (-2.0, 0.0, 1.2, 3.0):
                st = RoverState(CENTRE[0] + rho * math.cos(th), CENTRE[1] + rho * math.sin(th),
                                psi, 0.05, 0.0)
                a1, a2 = dyn.track_slips(st)
                f = field.resistance(st.x_m, st.y_m) / (2.0 - a1 - a2)
                worst_rough = min(worst_rough, abs(dyn.true_disturbance(st, TrackInputs(f, f))))
    assert worst_normal <= z_normal_max * (1 + 1e-9)
    # the grid does hit the ripple maximum
    assert worst_normal == pytest.approx(z_normal_max, rel=1e-3)
    assert worst_normal < 0.32
    assert worst_rough > 0.48


# ================================= dynamics ===========================================

def _flat_dynamics(substeps=9):
    return CrawlerDynamics(rover=default_rover_parameters(), field=_field([]), substeps=substeps)


def test_wrap_angle_hand_values():
    assert wrap_angle(math.pi) == pytest.approx(math.pi)
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)        # (-pi, pi]
    assert wrap_angle(3 * math.pi / 2) == pytest.approx(-math.pi / 2)
    assert wrap_angle(6.2) == pytest.approx(6.2 - 2 * math.pi)
    assert wrap_angle(-7.0) == pytest.approx(-7.0 + 2 * math.pi)
    assert wrap_angle(0.0) == 0.0


@pytest.mark.parametrize('f1, f2', [(0.03, 0.03), (-0.04, -0.04), (0.0, 0.0), (0.043, 0.043)])
def test_rest_below_resistance_stays_exactly_at_rest(f1, f2):
    # drive = 0.95 * (F1 + F2) <= 0.95 * 0.086 = 0.0817 < R_x(0, 0) = R_x0 = 0.08328 N
    dyn = _flat_dynamics()
    state = RoverState(0.0, 0.0, 0.0, 0.0, 0.0)
    for _ in range(500):
        state = dyn.step(state, TrackInputs(f1, f2), 0.09)
        assert state.v_mps == 0.0
        assert state.x_m == 0.0 and state.y_m == 0.0
    assert forward_acceleration(v_mps=0.0, drive_n=0.0817, resistance_n=R_X0, mass_kg=M) == 0.0
    assert forward_acceleration(v_mps=0.0, drive_n=-0.0817, resistance_n=R_X0, mass_kg=M) == 0.0


def test_drive_above_resistance_accelerates_with_closed_form():
    # F1 = F2 = 0.1 N, a = 0.05: drive = 0.95 * 0.2 = 0.19 N; at x = 0 dR/dx = 0 (ripple min),
    # acc = (0.19 - 0.0832768) / 0.48 = 0.222340 m/s^2; over dt = 0.09 s:
    # v = 0.02001 m/s, x = acc dt^2 / 2 = 9.0048e-4 m (R_x changes only to 2nd order in x).
    acc = (0.19 - R_X0) / M
    assert acc == pytest.approx(0.222340, rel=1e-5)
    assert forward_acceleration(v_mps=0.0, drive_n=0.19, resistance_n=R_X0,
                                mass_kg=M) == pytest.approx(acc)
    dyn = _flat_dynamics()
    s = dyn.step(RoverState(0.0, 0.0, 0.0, 0.0, 0.0), TrackInputs(0.1, 0.1), 0.09)
    assert s.v_mps == pytest.approx(acc * 0.09, rel=1e-6)
    assert s.x_m == pytest.approx(0.5 * acc * 0.09 ** 2, rel=1e-6)
    assert s.y_m == pytest.approx(0.0, abs=1e-15)
    assert s.omega_radps == 0.0 and s.psi_rad == 0.0
    # Backwards from rest: drive -0.19 N -> acc = -(0.19 - R_x0)/m
    s = dyn.step(RoverState(0.0, 0.0, 0.0, 0.0, 0.0), TrackInputs(-0.1, -0.1), 0.09)
    assert s.v_mps == pytest.approx(-acc * 0.09, rel=1e-6)


@pytest.mark.parametrize('v0', [0.05, -0.05, 0.003])
def test_coasting_stops_exactly_and_never_reverses(v0):
    # Zero thrust: decel R_x0/m = 0.173493 m/s^2 -> v0 = 0.05 stops after 0.288 s (~3.2 steps)
    # stopping distance v0^2 / (2 R_x0/m) = 0.0025 / 0.346987 = 7.205e-3 m.
    dyn = _flat_dynamics()
    state = RoverState(0.0, 0.0, 0.0, v0, 0.0)
    speeds = []
    for _ in range(30):
        state = dyn.step(state, TrackInputs(0.0, 0.0), 0.09)
        speeds.append(state.v_mps)
        assert math.copysign(1.0, v0) * state.v_mps >= 0.0
    assert speeds[-1] == 0.0
    first_zero = speeds.index(0.0)
    assert all(s == 0.0 for s in speeds[first_zero:])
    assert first_zero <= math.ceil(abs(v0) / (R_X0 / M) / 0.09)
    stop = v0 * abs(v0) / (2 * R_X0 / M)
    # the last 10 ms substep cuts the stop short by at most (a h) h = 1.7e-5 m
    assert state.x_m == pytest.approx(stop, abs=2e-5)


def test_yaw_acceleration_sign_and_hand_value():
    rover = default_rover_parameters()
    # F1 = 0.2, F2 = 0.1, a = 0.05:
    #   (b/J)((0.01 - 0.005) - 0.1) = (0.055/0.00594)(-0.095) = -0.879630
    acc = yaw_acceleration(f1_n=0.2, f2_n=0.1, a1=0.05, a2=0.05, rover=rover)
    assert acc == pytest.approx(-0.055 / 0.00594 * 0.095, rel=1e-12)
    assert acc == pytest.approx(-0.879630, rel=1e-5)
    swapped = yaw_acceleration(f1_n=0.1, f2_n=0.2, a1=0.05, a2=0.05, rover=rover)
    assert swapped == pytest.approx(-acc)
    dyn = _flat_dynamics()
    s = dyn.step(RoverState(0.0, 0.0, 0.0, 0.0, 0.0), TrackInputs(0.2, 0.1), 0.09)
    assert s.omega_radps == pytest.approx(acc * 0.09, rel=1e-9)
    assert s.omega_radps < 0.0 and s.psi_rad < 0.0
    assert s.psi_rad == pytest.approx(0.5 * acc * 0.09 ** 2, rel=1e-9)  # trapezoid is exact here


@pytest.mark.parametrize('psi', [0.0, 0.7, 2.5, -1.9, math.pi])
def test_straight_line_kinematics(psi):
    dyn = _flat_dynamics()
    x0, y0, v0 = 0.4, -0.3, 0.05
    r = dyn.field.resistance(x0, y0)
    f = r / (2 * 0.95)              # drive balances the resistance: v stays ~ v0
    s = dyn.step(RoverState(x0, y0, psi, v0, 0.0), TrackInputs(f, f), 0.09)
    dx, dy = s.x_m - x0, s.y_m - y0
    d = math.hypot(dx, dy)
    assert d == pytest.approx(v0 * 0.09, rel=1e-3)
    assert dx == pytest.approx(d * math.cos(psi), abs=1e-15)
    assert dy == pytest.approx(d * math.sin(psi), abs=1e-15)
    assert s.psi_rad == pytest.approx(wrap_angle(psi), abs=1e-15)


def test_thrusts_from_force_moment_inverts_eqs_13_19():
    rng = np.random.default_rng(7)
    b = 0.055
    for u, m in rng.uniform(-1.0, 1.0, size=(50, 2)):
        t = thrusts_from_force_moment(u_c_n=u, m_c_nm=0.05 * m, half_gauge_b_m=b)
        assert t.f1_n + t.f2_n == pytest.approx(u, abs=1e-15)
        assert b * (t.f1_n - t.f2_n) == pytest.approx(0.05 * m, abs=1e-15)
    # hand: U = 0.3, M = 0.011 -> M/b = 0.2 -> F1 = 0.25, F2 = 0.05
    t = thrusts_from_force_moment(u_c_n=0.3, m_c_nm=0.011, half_gauge_b_m=b)
    assert t.f1_n == pytest.approx(0.25) and t.f2_n == pytest.approx(0.05)


def test_slip_model_and_drive_force_hand_values():
    rover = default_rover_parameters()
    assert slip_ratio(0.0, rover) == pytest.approx(0.05)
    assert slip_ratio(0.5, rover) == pytest.approx(0.15)
    assert slip_ratio(1.7, rover) == pytest.approx(0.25)     # saturates at slip_rough
    # (1 - 0.1) 0.2 + (1 - 0.3) 0.1 = 0.18 + 0.07
    assert drive_force(0.2, 0.1, 0.1, 0.3) == pytest.approx(0.25)


def test_odometry_noise_statistics():
    noise = OdometryNoise(speed_std_mps=0.002, yaw_rate_std_radps=0.005)
    rng = np.random.default_rng(12345)
    state = RoverState(1.0, 2.0, 0.3, 0.04, -0.02)
    n = 20000
    draws = np.array([measure_odometry(state, noise, rng) for _ in range(n)])
    for col, true, sd in ((0, 0.04, 0.002), (1, -0.02, 0.005)):
        e = draws[:, col] - true
        assert abs(e.mean()) < 5.0 * sd / math.sqrt(n)
        var_ratio = e.var(ddof=1) / sd ** 2          # (n-1) s^2/sigma^2 ~ chi2(n-1)
        lo, hi = scipy.stats.chi2.ppf([1e-6, 1 - 1e-6], n - 1) / (n - 1)
        assert lo < var_ratio < hi
    assert abs(np.corrcoef(draws[:, 0], draws[:, 1])[0, 1]) < 5.0 / math.sqrt(n)
    # seeded: the same seed gives the same draws; zero noise gives the truth exactly
    a = measure_odometry(state, noise, np.random.default_rng(3))
    b = measure_odometry(state, noise, np.random.default_rng(3))
    assert a == b
    assert measure_odometry(state, OdometryNoise(speed_std_mps=0.0, yaw_rate_std_radps=0.0),
                            rng) == (0.04, -0.02)


def test_rover_and_dynamics_reject_bad_values():
    with pytest.raises(DynamicsError, match='mass_kg'):
        default_rover_parameters(mass_kg=-0.48)
    with pytest.raises(DynamicsError, match='slip_rough'):
        default_rover_parameters(slip_rough=1.0)
    with pytest.raises(DynamicsError, match='substeps'):
        CrawlerDynamics(rover=default_rover_parameters(), field=_field([]), substeps=0)
    with pytest.raises(DynamicsError, match='F1'):
        _flat_dynamics().step(RoverState(0, 0, 0, 0, 0), TrackInputs(float('nan'), 0.0), 0.09)


# ================================= sensor =============================================

def test_range_bearing_hand_values():
    r, phi = range_bearing(0.0, 0.0, 0.0, 3.0, 4.0)
    assert r == pytest.approx(5.0) and phi == pytest.approx(math.atan2(4.0, 3.0))
    # rover at (1, 1) heading pi/2, landmark at (0, 1): world angle pi, bearing pi - pi/2 = pi/2
    r, phi = range_bearing(1.0, 1.0, math.pi / 2, 0.0, 1.0)
    assert r == pytest.approx(1.0) and phi == pytest.approx(math.pi / 2)
    # wrap near +-pi: heading 3.0, landmark at world angle -3.0 -> -6.0 + 2 pi = 0.283185
    r, phi = range_bearing(0.0, 0.0, 3.0, 2 * math.cos(-3.0), 2 * math.sin(-3.0))
    assert r == pytest.approx(2.0) and phi == pytest.approx(2 * math.pi - 6.0, abs=1e-12)
    # heading -3.0, landmark at world angle 3.0 -> 6.0 - 2 pi = -0.283185
    _, phi = range_bearing(0.0, 0.0, -3.0, math.cos(3.0), math.sin(3.0))
    assert phi == pytest.approx(6.0 - 2 * math.pi, abs=1e-12)
    # heading pi, landmark behind in the world (-x) is straight ahead: bearing 0
    _, phi = range_bearing(0.0, 0.0, math.pi, -1.0, 0.0)
    assert phi == pytest.approx(0.0, abs=1e-12)


def test_sensor_visibility_range_min_range_fov():
    cfg = SensorConfig(max_range_m=3.0, min_range_m=0.05, field_of_view_rad=math.pi,
                       range_noise_std_m=0.0, bearing_noise_std_rad=0.0)
    landmarks = [
        (2.0, 0.5),    # 0: r = 2.06, bearing 14 deg -> visible
        (3.5, 0.0),    # 1: beyond 3 m
        (0.03, 0.0),   # 2: inside the 5 cm blind zone
        (-1.0, 0.2),   # 3: behind (bearing 169 deg > 90 deg)
        (0.3, 1.5),    # 4: bearing 78.7 deg -> visible
        (0.2, -1.5),   # 5: bearing -82.4 deg -> visible
        (-0.1, -1.0),  # 6: bearing -95.7 deg -> outside
        (2.9, 0.0),    # 7: inside range
    ]
    sensor = RangeBearingSensor(config=cfg, landmarks_xy=landmarks)
    dets = sensor.observe(0.0, 0.0, 0.0, np.random.default_rng(0))
    assert [d.landmark_index for d in dets] == [0, 4, 5, 7]
    d0 = dets[0]
    assert d0.range_m == pytest.approx(math.hypot(2.0, 0.5))
    assert d0.bearing_rad == pytest.approx(math.atan2(0.5, 2.0))
    # turning the rover to face -x makes landmark 3 visible and 0 invisible
    dets = sensor.observe(0.0, 0.0, math.pi, np.random.default_rng(0))
    assert 3 in [d.landmark_index for d in dets] and 0 not in [d.landmark_index for d in dets]
    # a narrow 40 deg FOV keeps only bearings within +-20 deg
    narrow = RangeBearingSensor(config=_sensor_config(field_of_view_rad=math.radians(40.0),
                                                      range_noise_std_m=0.0,
                                                      bearing_noise_std_rad=0.0),
                                landmarks_xy=landmarks)
    assert narrow.visible(0.0, 0.0, 0.0) == [0, 7]


def test_noise_free_observations_are_range_bearing_bit_for_bit():
    # visible() and observe() inline eqs. (39)-(40) for speed: the same doubles as range_bearing
    landmarks = [[2.0, 0.5], [-1.0, 2.0], [0.3, -2.9], [2.9, 0.1], [0.02, 0.0], [-2.5, -1.5]]
    sensor = RangeBearingSensor(config=_sensor_config(range_noise_std_m=0.0,
                                                      bearing_noise_std_rad=0.0),
                                landmarks_xy=landmarks)
    rng = np.random.default_rng(3)
    seen = 0
    for x, y, psi in rng.uniform([-1.0, -1.0, -math.pi], [1.0, 1.0, math.pi], size=(200, 3)):
        dets = sensor.observe(float(x), float(y), float(psi), np.random.default_rng(0))
        assert [d.landmark_index for d in dets] == sensor.visible(float(x), float(y), float(psi))
        for d in dets:
            lx, ly = landmarks[d.landmark_index]
            assert (d.range_m, d.bearing_rad) == range_bearing(float(x), float(y), float(psi),
                                                               lx, ly)
        seen += len(dets)
    assert seen > 200


def test_sensor_noise_statistics():
    cfg = _sensor_config(range_noise_std_m=0.01, bearing_noise_std_rad=math.pi / 180.0)
    sensor = RangeBearingSensor(config=cfg, landmarks_xy=[(2.0, 1.0)])
    rng = np.random.default_rng(2024)
    r_true, phi_true = math.hypot(1.5, 1.2), math.atan2(1.2, 1.5) - 0.2
    n = 10000
    er, ep = [], []
    for _ in range(n):
        (d,) = sensor.observe(0.5, -0.2, 0.2, rng)
        er.append(d.range_m - r_true)
        ep.append(d.bearing_rad - phi_true)
    lo, hi = scipy.stats.chi2.ppf([1e-6, 1 - 1e-6], n - 1) / (n - 1)
    for e, sd in ((np.array(er), 0.01), (np.array(ep), math.pi / 180.0)):
        assert abs(e.mean()) < 5.0 * sd / math.sqrt(n)
        assert lo < e.var(ddof=1) / sd ** 2 < hi


def test_sensor_errors():
    with pytest.raises(SensorError, match='empty'):
        RangeBearingSensor(config=_sensor_config(), landmarks_xy=[])
    with pytest.raises(SensorError, match='pairs'):
        RangeBearingSensor(config=_sensor_config(), landmarks_xy=[1.0, 2.0, 3.0])
    with pytest.raises(SensorError, match='min_range_m'):
        _sensor_config(min_range_m=5.0, max_range_m=3.0)
    with pytest.raises(SensorError, match='max_range_m'):
        _sensor_config(max_range_m=float('nan'))
    sensor = RangeBearingSensor(config=_sensor_config(), landmarks_xy=[(1.0, 1.0)])
    with pytest.raises(SensorError, match='x_m'):
        sensor.observe(float('nan'), 0.0, 0.0, np.random.default_rng(0))


def test_ragged_landmark_list_raises_sensor_error():
    try:
        RangeBearingSensor(config=_sensor_config(), landmarks_xy=[[1.0, 2.0], [3.0]])
    except SensorError as exc:
        assert 'landmark' in str(exc)
        return
    raise AssertionError('no error raised')
