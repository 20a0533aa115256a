"""DI controller (eqs. 7-20) with LQR gains: closed forms, Riccati equations, plant inversion."""

from __future__ import annotations

import math

import numpy as np
import pytest
import scipy.linalg

from rover_control.di import (
    ControlError,
    DiController,
    body_frame_error,
    double_integrator_zoh,
    heading_error,
    lqr_gain_continuous_double_integrator,
    lqr_gain_discrete,
    rotational_moment,
    saturate_tracks,
    translational_force,
)
from rover_common.angles import wrap_angle
from rover_control.settings import default_config
from rover_sim.dynamics import drive_force, forward_acceleration, yaw_acceleration
from rover_sim.settings import default_rover_parameters

A_C = np.array([[0.0, 1.0], [0.0, 0.0]])
B_C = np.array([[0.0], [1.0]])


@pytest.mark.parametrize(
    'q1, q2, r', [(100.0, 100.0, 1.0), (1.0, 0.0, 1.0), (4.0, 9.0, 0.5), (0.3, 2.0, 7.0)]
)
def test_continuous_closed_form_matches_care(q1, q2, r):
    k1, k2 = lqr_gain_continuous_double_integrator(q1, q2, r)
    p = scipy.linalg.solve_continuous_are(A_C, B_C, np.diag([q1, q2]), np.array([[r]]))
    k = (B_C.T @ p / r).reshape(2)
    assert k1 == pytest.approx(k[0], rel=1e-9)
    assert k2 == pytest.approx(k[1], rel=1e-9)
    # Table II values by hand: k1 = sqrt(100) = 10, k2 = sqrt(100 + 20) = 10.954451
    if (q1, q2, r) == (100.0, 100.0, 1.0):
        assert (k1, k2) == pytest.approx((10.0, math.sqrt(120.0)))


def _discrete_riccati_by_iteration(a, b, q, r, iters=100000):
    p = q.copy()
    for _ in range(iters):
        s = r + (b.T @ p @ b).item()
        k = (b.T @ p @ a) / s
        p_new = a.T @ p @ a - s * (k.T @ k) + q
        if np.max(np.abs(p_new - p)) < 1e-13 * max(1.0, np.max(np.abs(p))):
            return p_new, k.reshape(2)
        p = p_new
    raise AssertionError('no convergence')


def test_zoh_discretisation_is_exact():
    a, b = double_integrator_zoh(0.09)
    # exact ZOH via the augmented matrix exponential
    aug = np.zeros((3, 3))
    aug[:2, :2], aug[:2, 2:] = A_C, B_C
    e = scipy.linalg.expm(aug * 0.09)
    np.testing.assert_allclose(a, e[:2, :2], atol=1e-15)
    np.testing.assert_allclose(b, e[:2, 2:], atol=1e-15)
    np.testing.assert_allclose(b.ravel(), [0.00405, 0.09])


@pytest.mark.parametrize('dt', [0.09, 0.01, 0.5])
def test_discrete_gain_matches_riccati_and_is_stable(dt):
    a, b = double_integrator_zoh(dt)
    k1, k2 = lqr_gain_discrete(a, b, (100.0, 100.0), 1.0)
    p, k_ref = _discrete_riccati_by_iteration(a, b, np.diag([100.0, 100.0]), 1.0)
    assert (k1, k2) == pytest.approx(tuple(k_ref), rel=1e-7)
    # DARE residual of the iterated P
    s = 1.0 + (b.T @ p @ b).item()
    resid = a.T @ p @ a - (a.T @ p @ b) @ (b.T @ p @ a) / s + np.diag([100.0, 100.0]) - p
    assert np.max(np.abs(resid)) < 1e-8 * np.max(np.abs(p))
    acl = a - b @ np.array([[k1, k2]])
    assert max(abs(np.linalg.eigvals(acl))) < 1.0


def test_discrete_gain_tends_to_continuous_gain():
    kc = np.array(lqr_gain_continuous_double_integrator(100.0, 100.0, 1.0))
    errs = []
    for dt in (0.09, 0.01, 0.001, 1e-4):
        # the sampled cost sum (x'Qx + u'Ru) dt -> integral; scaling Q and R together by dt
        # leaves K unchanged, so the discrete gain for (Q, R) itself tends to the continuous one
        a, b = double_integrator_zoh(dt)
        kd = np.array(lqr_gain_discrete(a, b, (100.0, 100.0), 1.0))
        errs.append(np.max(np.abs(kd - kc) / kc))
    assert errs == sorted(errs, reverse=True)  # monotone convergence
    assert errs[-1] < 1e-3
    assert errs[0] > 10 * errs[-1]


def test_controller_uses_the_discrete_gain_at_0_09s():
    ctl = DiController(config=default_config())
    a, b = double_integrator_zoh(0.09)
    _, k_ref = _discrete_riccati_by_iteration(a, b, np.diag([100.0, 100.0]), 1.0)
    assert ctl.gain == pytest.approx(tuple(k_ref), rel=1e-7)


def test_body_frame_error_rotation_hand_values():
    # psi = 0: identity
    assert body_frame_error(x_m=2.0, y_m=1.0, psi_rad=0.0, x_c_m=1.0, y_c_m=3.0) == pytest.approx(
        (1.0, -2.0)
    )
    # psi = pi/2: body x = world y, body y = world -x -> world (1, 0) is (0, -1) in the body
    fwd, lat = body_frame_error(x_m=1.0, y_m=0.0, psi_rad=math.pi / 2, x_c_m=0.0, y_c_m=0.0)
    assert fwd == pytest.approx(0.0, abs=1e-15) and lat == pytest.approx(-1.0)
    # psi = pi/4, world error (1, 1) -> (sqrt 2, 0)
    fwd, lat = body_frame_error(x_m=1.0, y_m=1.0, psi_rad=math.pi / 4, x_c_m=0.0, y_c_m=0.0)
    assert fwd == pytest.approx(math.sqrt(2.0)) and lat == pytest.approx(0.0, abs=1e-15)
    # general: equals C^{B/I} = [[c, s], [-s, c]] applied to (x - x_c)
    rng = np.random.default_rng(1)
    for psi, ex, ey in rng.uniform(-3, 3, size=(20, 3)):
        c, s = math.cos(psi), math.sin(psi)
        rot = np.array([[c, s], [-s, c]])
        exp = rot @ np.array([ex, ey])
        got = body_frame_error(x_m=ex + 0.5, y_m=ey - 1.0, psi_rad=psi, x_c_m=0.5, y_c_m=-1.0)
        assert got == pytest.approx(tuple(exp), abs=1e-12)
        # the rotation preserves length
        assert math.hypot(*got) == pytest.approx(math.hypot(ex, ey), abs=1e-12)


def test_heading_error_wraps():
    assert heading_error(3.1, -3.1) == pytest.approx(6.2 - 2 * math.pi)  # -0.0832
    assert heading_error(-3.1, 3.1) == pytest.approx(2 * math.pi - 6.2)  # +0.0832
    assert heading_error(0.5, 0.2) == pytest.approx(0.3)
    assert heading_error(math.pi, 0.0) == pytest.approx(math.pi)  # (-pi, pi]
    assert heading_error(0.0, math.pi) == pytest.approx(math.pi)
    assert wrap_angle(-math.pi) == pytest.approx(math.pi)


def test_force_and_moment_hand_values():
    # eq. (13): U_c = 0.48 (0.2 + 0.5) = 0.336 ; eq. (19): M_c = -0.00594 (-0.1 + 2) = -0.011286
    assert translational_force(mass_kg=0.48, z_t1_hat=-0.2, v_t=0.5) == pytest.approx(0.336)
    assert rotational_moment(inertia_kgm2=0.00594, z_r1_hat=0.1, v_r=2.0) == pytest.approx(
        -0.011286
    )


def _fixed_point_thrusts(*, r_x, a1, a2, v_t, v_r, rover):
    """Thrusts realise x_b'' = v_t, psi'' = v_r in plant (1)-(2).

    Solved by hand:

    (1 - a1) F1 + (1 - a2) F2 = R_x + m v_t
    b (1 - a1) F1 - b (1 - a2) F2 = -J v_r
    """
    b, m, j = rover.half_gauge_b_m, rover.mass_kg, rover.inertia_kgm2
    mat = np.array([[1 - a1, 1 - a2], [b * (1 - a1), -b * (1 - a2)]])
    return np.linalg.solve(mat, [r_x + m * v_t, -j * v_r])


@pytest.mark.parametrize('a1, a2', [(0.05, 0.05), (0.25, 0.05), (0.1, 0.2)])
@pytest.mark.parametrize('pose', [(1.2, 3.0, 0.1, 0.03, 0.02), (2.0, 3.3, -0.4, 0.05, -0.05)])
def test_dynamic_inversion_with_exact_disturbance_gives_double_integrators(a1, a2, pose):
    rover = default_rover_parameters()
    cfg = default_config(max_track_thrust_n=10.0)
    ctl = DiController(config=cfg)
    x, y, psi, v, w = pose
    state_and_target = dict(x_m=x, y_m=y, psi_rad=psi, speed_mps=v, yaw_rate_radps=w,
                            x_c_m=x + 0.08, y_c_m=y + 0.01, psi_c_rad=psi + 0.05)
    r_x = 0.1
    probe = ctl.compute(z_t1_hat=0.0, z_r1_hat=0.0, **state_and_target)
    f1, f2 = _fixed_point_thrusts(r_x=r_x, a1=a1, a2=a2, v_t=probe.v_t, v_r=probe.v_r, rover=rover)
    # exact disturbances of eqs. (12), (18) at those thrusts (v > 0: sgn = +1)
    z_t1 = (-r_x - (a1 * f1 + a2 * f2)) / rover.mass_kg
    z_r1 = rover.half_gauge_b_m / rover.inertia_kgm2 * (a1 * f1 - a2 * f2)
    cmd = ctl.compute(z_t1_hat=z_t1, z_r1_hat=z_r1, **state_and_target)
    assert not cmd.saturated
    assert (cmd.f1_n, cmd.f2_n) == pytest.approx((f1, f2), rel=1e-9)
    # plug the commanded thrusts into the plant cores (1)-(2)
    xdd = forward_acceleration(
        v_mps=v,
        drive_n=drive_force(cmd.f1_n, cmd.f2_n, a1, a2),
        resistance_n=r_x,
        mass_kg=rover.mass_kg,
    )
    psidd = yaw_acceleration(f1_n=cmd.f1_n, f2_n=cmd.f2_n, a1=a1, a2=a2, rover=rover)
    assert xdd == pytest.approx(cmd.v_t, rel=1e-9, abs=1e-12)
    assert psidd == pytest.approx(cmd.v_r, rel=1e-9, abs=1e-12)
    # and v_t, v_r are the LQR laws on the body-frame errors (eqs. 14, 20)
    k1, k2 = ctl.gain
    e_fwd = math.cos(psi) * (-0.08) + math.sin(psi) * (-0.01)
    assert cmd.v_t == pytest.approx(-(k1 * e_fwd + k2 * v))
    assert cmd.v_r == pytest.approx(-(k1 * (-0.05) + k2 * w))


def test_controller_drives_toward_command():
    ctl = DiController(config=default_config())
    # command 0.1 m ahead, heading command to the left of psi: forward push, CCW turn
    cmd = ctl.compute(
        x_m=0.0,
        y_m=0.0,
        psi_rad=0.0,
        speed_mps=0.0,
        yaw_rate_radps=0.0,
        x_c_m=0.1,
        y_c_m=0.0,
        psi_c_rad=0.2,
        z_t1_hat=0.0,
        z_r1_hat=0.0,
    )
    assert cmd.v_t > 0.0 and cmd.u_c_n > 0.0
    assert cmd.v_r > 0.0
    # positive psi'' needs F1 < F2 (eq. 2: positive F1 - F2 turns toward negative psi)
    assert cmd.f1_n < cmd.f2_n and cmd.m_c_nm < 0.0
    # hold: only rate damping, no feed-forward
    hold = ctl.compute(
        x_m=0.0,
        y_m=0.0,
        psi_rad=0.0,
        speed_mps=0.01,
        yaw_rate_radps=0.0,
        x_c_m=5.0,
        y_c_m=5.0,
        psi_c_rad=2.0,
        z_t1_hat=-0.3,
        z_r1_hat=0.2,
        hold=True,
    )
    assert hold.v_t == pytest.approx(-ctl.gain[1] * 0.01) and hold.v_r == 0.0
    assert hold.u_c_n == pytest.approx(0.48 * hold.v_t)


def test_saturation_limits_and_preserves_moment():
    b, fmax = 0.055, 0.6
    rng = np.random.default_rng(3)
    for u, m in rng.uniform(-1, 1, size=(500, 2)) * np.array([3.0, 0.1]):
        u2, m2, sat = saturate_tracks(u_c_n=u, m_c_nm=m, half_gauge_b_m=b, max_thrust_n=fmax)
        f1, f2 = 0.5 * (u2 + m2 / b), 0.5 * (u2 - m2 / b)
        assert abs(f1) <= fmax + 1e-12 and abs(f2) <= fmax + 1e-12
        assert abs(u2) <= abs(u) + 1e-15 and u2 * u >= 0.0
        if abs(m / b) <= 2 * fmax:
            assert m2 == pytest.approx(m, abs=1e-15)  # the moment has priority
        else:
            assert abs(m2) == pytest.approx(2 * fmax * b) and u2 == pytest.approx(0.0, abs=1e-15)
        within = abs(0.5 * (u + m / b)) <= fmax and abs(0.5 * (u - m / b)) <= fmax
        assert sat == (not within)
        if within:
            assert u2 == u and m2 == pytest.approx(m, rel=1e-15, abs=1e-18)
    # hand: U = 1.0, M = 0.0165 (F1 - F2 = 0.3): room = 1.2 - 0.3 = 0.9 -> F1 = 0.6, F2 = 0.3
    u2, m2, sat = saturate_tracks(u_c_n=1.0, m_c_nm=0.0165, half_gauge_b_m=b, max_thrust_n=fmax)
    assert sat and u2 == pytest.approx(0.9) and m2 == pytest.approx(0.0165)


def test_controller_config_validation():
    with pytest.raises(ControlError, match='mass_kg'):
        default_config(mass_kg=-1.0)
    with pytest.raises(ControlError, match='lqr_q'):
        default_config(lqr_q=(1.0, float('nan')))
    with pytest.raises(ControlError):
        DiController(config=default_config()).compute(
            x_m=float('nan'),
            y_m=0.0,
            psi_rad=0.0,
            speed_mps=0.0,
            yaw_rate_radps=0.0,
            x_c_m=0.0,
            y_c_m=0.0,
            psi_c_rad=0.0,
            z_t1_hat=0.0,
            z_r1_hat=0.0,
        )


# -- the stepper (one step of the graph's di_controller) ------------------------------------
def test_stepper_holds_exactly_when_the_velocity_is_zero() -> None:
    """The hold rule is Velocity.hold: (0, 0) holds, any other velocity tracks the setpoint."""
    from rover_common.messages import Disturbance, Odometry, Pose2D, Velocity
    from rover_control.settings import default_values
    from rover_control.stepper import build_controller_stepper

    stepper = build_controller_stepper(default_values())
    ctl = DiController(config=default_config())
    pose, setpoint = Pose2D(1.0, 3.0, 0.1), Pose2D(1.5, 3.2, 0.4)
    dist, odo = Disturbance(0.2, -0.1), Odometry(0.03, 0.02)
    for k, (velocity, hold) in enumerate(((Velocity(0.0, 0.0), True),
                                          (Velocity(0.0, 1e-12), False),
                                          (Velocity(-0.0, 0.0), True))):
        thrust = stepper.step(k * 90_000_000, pose, setpoint, velocity, dist, odo)
        cmd = ctl.compute(x_m=1.0, y_m=3.0, psi_rad=0.1, speed_mps=0.03, yaw_rate_radps=0.02,
                          x_c_m=1.5, y_c_m=3.2, psi_c_rad=0.4, z_t1_hat=0.2, z_r1_hat=-0.1,
                          hold=hold)
        assert thrust == (cmd.u_c_n, cmd.m_c_nm)
    with pytest.raises(ControlError, match='not after the previous'):
        stepper.step(90_000_000, pose, setpoint, Velocity(0.1, 0.0), dist, odo)
    stepper.reconfigure({**default_values(), 'max_track_thrust_n': 1e-3})
    thrust = stepper.step(3 * 90_000_000, pose, setpoint, Velocity(0.1, 0.0), dist, odo)
    assert abs(thrust.u_c_n) + abs(thrust.m_c_nm / 0.055) <= 2e-3 + 1e-15
    with pytest.raises(ControlError, match='watchdog_periods must be an integer >= 0'):
        build_controller_stepper({**default_values(), 'watchdog_periods': -1})
