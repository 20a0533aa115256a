"""The iterated EKF update (rover_slam.iterated; ``update_iterations`` > 1).

Checked against: the EKF update (one iteration is it, bit for bit), the cost the IEKF minimises
(central finite differences of its gradient vanish at the converged estimate, and the EKF's
estimate does not), the covariance formula with H at the converged point, built densely, and the
configuration's checks.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rover_common.angles import wrap_angle_slam as wrap_angle
from rover_slam.filter import EkfSlam, EkfSlamError, RangeBearing
from rover_slam.iterated import iterated_update
from rover_slam.models import (
    apply_correction,
    observation_jacobian,
    observation_model,
    sparse_innovation,
)
from rover_slam.settings import default_config

R_RANGE, R_BEARING = 0.01 ** 2, math.radians(1.0) ** 2


def prior(pose_std: float = 0.3, heading_std: float = 0.2) -> tuple[np.ndarray, np.ndarray]:
    """Pose + one landmark 1.5 m ahead, a wide pose prior (strongly nonlinear), correlated."""
    x = np.array([0.2, -0.1, 0.3, 1.5, 0.6])
    rng = np.random.default_rng(7)
    a = rng.normal(size=(5, 5)) * 0.02
    P = np.diag([pose_std ** 2, pose_std ** 2, heading_std ** 2, 0.05 ** 2, 0.05 ** 2]) + a @ a.T
    return x, 0.5 * (P + P.T)


Z = (1.2, 0.25)  # an observation far from the prior's prediction (range 1.3 m, bearing 0.07)


def cost(x: np.ndarray, x0: np.ndarray, P: np.ndarray) -> float:
    """Return the MAP cost of one observation: prior term + observation term (bearing wrapped)."""
    d = x - x0
    d[2] = wrap_angle(float(d[2]))
    dx, dy = x[3] - x[0], x[4] - x[1]
    res = np.array([Z[0] - math.hypot(dx, dy), wrap_angle(Z[1] - math.atan2(dy, dx) + x[2])])
    return float(d @ np.linalg.solve(P, d) + res[0] ** 2 / R_RANGE + res[1] ** 2 / R_BEARING)


def gradient(x: np.ndarray, x0: np.ndarray, P: np.ndarray, eps: float = 1e-7) -> np.ndarray:
    """Central finite differences of :func:`cost`."""
    out = np.empty(5)
    for i in range(5):
        e = np.zeros(5)
        e[i] = eps
        out[i] = (cost(x + e, x0, P) - cost(x - e, x0, P)) / (2 * eps)
    return out


def ekf(x: np.ndarray, P: np.ndarray, z: tuple[float, float] = Z
        ) -> tuple[np.ndarray, np.ndarray]:
    """Apply the EKF update of models (sparse_innovation + apply_correction) to copies."""
    x, P = x.copy(), P.copy()
    nu, hp, s_inv = sparse_innovation(x, P, *z, 0, r_range_m2=R_RANGE, r_bearing_rad2=R_BEARING)
    apply_correction(x, P, nu, hp, s_inv)
    return x, P


def iekf(x: np.ndarray, P: np.ndarray, iterations: int, z: tuple[float, float] = Z
         ) -> tuple[np.ndarray, np.ndarray, float]:
    """:func:`iterated_update` on copies; returns them and the NIS."""
    x, P = x.copy(), P.copy()
    value = iterated_update(x, P, *z, 0, r_range_m2=R_RANGE, r_bearing_rad2=R_BEARING,
                            iterations=iterations)
    assert value is not None
    return x, P, value


def test_one_iteration_is_the_ekf_update_bit_for_bit() -> None:
    x0, P0 = prior()
    x_ekf, P_ekf = ekf(x0, P0)
    x_it, P_it, _ = iekf(x0, P0, 1)
    assert np.array_equal(x_it, x_ekf) and np.array_equal(P_it, P_ekf)


def test_converged_iterate_minimises_the_map_cost_the_ekf_does_not() -> None:
    x0, P0 = prior()
    x_ekf, _ = ekf(x0, P0)
    x_it, _, _ = iekf(x0, P0, 50)
    g_it, g_ekf = gradient(x_it, x0, P0), gradient(x_ekf, x0, P0)
    # scale: the gradient of the observation term alone at the prior
    scale = float(np.linalg.norm(gradient(x0, x0, P0)))
    assert np.linalg.norm(g_it) < 1e-5 * scale
    assert np.linalg.norm(g_ekf) > 1e-3 * scale  # this prior is nonlinear enough to matter
    assert cost(x_it, x0, P0) < cost(x_ekf, x0, P0)


def test_covariance_uses_h_at_the_last_linearisation_point() -> None:
    x0, P0 = prior()
    x_it, P_it, _ = iekf(x0, P0, 50)
    # the converged point's H (dense), P+ = P - P H^T (H P H^T + R)^-1 H P
    h_pose, h_lm = observation_jacobian(x_it[:3], x_it[3:])
    H = np.hstack([h_pose, h_lm])
    S = H @ P0 @ H.T + np.diag([R_RANGE, R_BEARING])
    expected = P0 - P0 @ H.T @ np.linalg.solve(S, H @ P0)
    np.testing.assert_allclose(P_it, expected, rtol=0, atol=1e-9 * np.abs(P0).max())


def test_nis_is_the_prior_innovations_and_a_near_linear_case_equals_the_ekf() -> None:
    x0, P0 = prior()
    nu, _, s_inv = sparse_innovation(x0, P0, *Z, 0, r_range_m2=R_RANGE, r_bearing_rad2=R_BEARING)
    i00, i01, i11 = s_inv
    assert iekf(x0, P0, 5)[2] == pytest.approx(
        nu[0] ** 2 * i00 + 2 * nu[0] * nu[1] * i01 + nu[1] ** 2 * i11, rel=1e-12)
    # a tight prior and an observation near its prediction: the model is linear over the
    # correction, the iterations change next to nothing
    x0, P0 = prior(pose_std=1e-3, heading_std=1e-3)
    h = observation_model(x0[:3], x0[3:])
    z = (float(h[0]) + 0.005, float(h[1]) + 0.005)
    x_ekf, P_ekf = ekf(x0, P0, z)
    x_it, P_it, _ = iekf(x0, P0, 10, z)
    # the difference is second order: below 1 % of the correction itself
    assert np.linalg.norm(x_it - x_ekf) < 1e-2 * np.linalg.norm(x_ekf - x0)
    assert np.abs(P_it - P_ekf).max() < 1e-2 * np.abs(P_ekf - P0).max()


def test_filter_iterates_only_when_configured_and_checks_the_setting() -> None:
    fej, cur = default_config(), default_config(linearization="current")
    assert fej.update_iterations == 1
    runs = {}
    for name, config in {"ekf": cur, "iekf1": default_config(linearization="current",
                                                             update_iterations=1),
                         "iekf": default_config(linearization="current",
                                                update_iterations=4)}.items():
        slam = EkfSlam(config=config)
        slam.update([RangeBearing(range_m=1.5, bearing_rad=0.2)], landmark_ids=[1])
        for _ in range(40):
            slam.predict(speed_mps=0.2, yaw_rate_radps=0.05, dt_s=0.09)
        slam.update([RangeBearing(range_m=0.9, bearing_rad=0.3)], landmark_ids=[1])
        runs[name] = slam.state
    assert np.array_equal(runs["ekf"], runs["iekf1"])
    assert not np.array_equal(runs["ekf"], runs["iekf"])
    with pytest.raises(EkfSlamError, match="needs linearization 'current'"):
        default_config(update_iterations=3)
    for bad in (0, 2.5, True):
        with pytest.raises(EkfSlamError, match="update_iterations must be an integer >= 1"):
            default_config(linearization="current", update_iterations=bad)
