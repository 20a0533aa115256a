"""Process noise Q_k of the EKF-SLAM prediction (rover_slam.models, rover_slam.filter).

Against hand values, finite differences of the motion model and a Monte Carlo of the filter
on its own model.
"""

from __future__ import annotations

import math

import numpy as np
import pytest
from scipy.stats import chi2

from rover_common.angles import wrap_angle_slam as wrap_angle
from rover_slam.filter import EkfSlam, EkfSlamError, RangeBearing
from rover_slam.models import (
    motion_input_jacobian,
    motion_model,
    observation_model,
    odometry_process_noise,
)
from rover_slam.settings import default_config

DT = 0.09
ODOM = (0.002, 0.005)  # sigma_V m/s, sigma_omega rad/s
FLOOR = (1e-4, 3e-5, 3e-5)  # along m/sqrt(s), cross m/sqrt(s), heading rad/sqrt(s)


def test_euler_q_matches_hand_values() -> None:
    """Psi = 30 deg: along variance (T sV)^2 + T sa^2 = 3.24e-8 + 9e-10, cross T sc^2 = 8.1e-11."""
    q = odometry_process_noise(
        (0.0, 0.0, math.pi / 6),
        speed_mps=0.2,
        yaw_rate_radps=0.5,
        dt_s=DT,
        odometry_noise_std=ODOM,
        model_error_std=FLOOR,
    )
    q_a, q_c = 3.33e-8, 8.1e-11
    expected = np.array(
        [
            [0.75 * q_a + 0.25 * q_c, math.sqrt(3) / 4 * (q_a - q_c), 0.0],
            [math.sqrt(3) / 4 * (q_a - q_c), 0.25 * q_a + 0.75 * q_c, 0.0],
            [0.0, 0.0, 2.025e-7 + 8.1e-11],  # (T s_omega)^2 + T s_psi^2
        ]
    )
    np.testing.assert_allclose(q, expected, rtol=1e-12, atol=1e-24)
    # Table III's 1 cm / 1 deg per step is ~3000x / ~1500x these variances
    assert 1e-4 / q[0, 0] > 2000 and (math.pi / 180) ** 2 / q[2, 2] > 1000


def test_midpoint_q_matches_hand_values() -> None:
    """Psi = 0, V = 0.2, omega = 1: h = 0.045 rad; G_u's omega column: T^2 V/2 (-sin h, cos h)."""
    q = odometry_process_noise(
        (0.0, 0.0, 0.0),
        speed_mps=0.2,
        yaw_rate_radps=1.0,
        dt_s=DT,
        odometry_noise_std=ODOM,
        model_error_std=(0.0, 0.0, 0.0),
        midpoint=True,
    )
    c, s, lever = math.cos(0.045), math.sin(0.045), 0.5 * DT * DT * 0.2
    sv2, sw2 = 0.002**2, 0.005**2
    t2 = DT * DT
    expected = np.array(
        [
            [
                t2 * c * c * sv2 + lever * lever * s * s * sw2,
                t2 * c * s * sv2 - lever * lever * c * s * sw2,
                -lever * s * DT * sw2,
            ],
            [0.0, t2 * s * s * sv2 + lever * lever * c * c * sw2, lever * c * DT * sw2],
            [0.0, 0.0, t2 * sw2],
        ]
    )
    expected = np.triu(expected) + np.triu(expected, 1).T
    np.testing.assert_allclose(q, expected, rtol=1e-12, atol=1e-24)


def _numeric_g_u(
    pose: np.ndarray, speed: float, yaw_rate: float, midpoint: bool, eps: float = 1e-6
) -> np.ndarray:
    """D f / d (V, omega) by central differences of eq. 38 (heading difference wrapped)."""
    cols = []
    for dv, dw in ((eps, 0.0), (0.0, eps)):
        plus = motion_model(
            pose, speed_mps=speed + dv, yaw_rate_radps=yaw_rate + dw, dt_s=DT, midpoint=midpoint
        )
        minus = motion_model(
            pose, speed_mps=speed - dv, yaw_rate_radps=yaw_rate - dw, dt_s=DT, midpoint=midpoint
        )
        diff = plus - minus
        diff[2] = wrap_angle(float(diff[2]))
        cols.append(diff / (2.0 * eps))
    return np.column_stack(cols)


@pytest.mark.parametrize("midpoint", [False, True])
@pytest.mark.parametrize(
    ("pose", "speed", "yaw_rate"),
    [
        (np.array([1.0, 3.0, 0.3]), 0.2, 0.5),
        (np.array([-2.0, 0.5, math.pi - 1e-3]), -0.15, -2.0),
        (np.array([0.0, 0.0, -1.2]), 0.0, 1.5),
    ],
)
def test_q_is_g_u_sigma_g_u_t_of_finite_differences(
    pose: np.ndarray, speed: float, yaw_rate: float, midpoint: bool
) -> None:
    g_num = _numeric_g_u(pose, speed, yaw_rate, midpoint)
    kwargs = {"speed_mps": speed, "yaw_rate_radps": yaw_rate, "dt_s": DT, "midpoint": midpoint}
    np.testing.assert_allclose(motion_input_jacobian(pose, **kwargs), g_num, atol=1e-9)
    q = odometry_process_noise(
        pose, **kwargs, odometry_noise_std=ODOM, model_error_std=(0.0, 0.0, 0.0)
    )
    sigma = np.diag(np.square(ODOM))
    np.testing.assert_allclose(q, g_num @ sigma @ g_num.T, rtol=1e-6, atol=1e-16)
    # the filter adds the same Q_k at its current heading (the interval's mean input, midpoint)
    config = default_config(
        initial_pose=tuple(pose),
        model_error_std=(0.0, 0.0, 0.0),
        motion_discretization="midpoint" if midpoint else "euler",
    )
    slam = EkfSlam(config=config)
    end = {"end_speed_mps": speed + 0.04, "end_yaw_rate_radps": yaw_rate - 0.2}
    mean_input = (speed + 0.02, yaw_rate - 0.1) if midpoint else (speed, yaw_rate)
    g_mean = _numeric_g_u(pose, *mean_input, midpoint)
    q_filter = slam.process_noise(speed_mps=speed, yaw_rate_radps=yaw_rate, dt_s=DT, **end)
    np.testing.assert_allclose(q_filter, g_mean @ sigma @ g_mean.T, rtol=1e-6, atol=1e-16)


def test_q_scales_with_dt_squared_and_the_floor_with_dt() -> None:
    pose = (0.0, 0.0, 0.4)
    kw = {"speed_mps": 0.2, "yaw_rate_radps": 0.3, "odometry_noise_std": ODOM}
    q1 = odometry_process_noise(pose, dt_s=DT, model_error_std=(0.0, 0.0, 0.0), **kw)
    q2 = odometry_process_noise(pose, dt_s=2 * DT, model_error_std=(0.0, 0.0, 0.0), **kw)
    np.testing.assert_allclose(q2, 4.0 * q1, rtol=1e-12)
    f1 = odometry_process_noise(pose, dt_s=DT, model_error_std=FLOOR, **kw) - q1
    f2 = odometry_process_noise(pose, dt_s=2 * DT, model_error_std=FLOOR, **kw) - q2
    np.testing.assert_allclose(f2, 2.0 * f1, rtol=1e-9, atol=1e-22)
    # the floor is isotropic in no way: along 1e-4, across 3e-5 -> eigenvalues T sa^2, T sc^2
    np.testing.assert_allclose(np.linalg.eigvalsh(f1[:2, :2]), [DT * 9e-10, DT * 1e-8], rtol=1e-9)


def test_table3_profile_adds_table_iii_per_step() -> None:
    config = default_config(process_noise_model="table3")
    slam = EkfSlam(config=config)
    for dt, v in ((0.09, 0.2), (0.5, -1.0)):
        np.testing.assert_array_equal(
            slam.process_noise(speed_mps=v, yaw_rate_radps=0.3, dt_s=dt),
            np.diag([1e-4, 1e-4, (math.pi / 180) ** 2]),
        )


def test_predict_uses_mean_input_and_mid_heading_or_the_printed_eq_38() -> None:
    start = {"speed_mps": 0.2, "yaw_rate_radps": 0.4, "dt_s": DT}
    end = {"end_speed_mps": 0.1, "end_yaw_rate_radps": 0.8}
    mid = EkfSlam(config=default_config(initial_pose=(1.0, 3.0, 0.5)))
    mid.predict(**start, **end)
    h = 0.5 + 0.5 * DT * 0.6  # mean omega 0.6, mean V 0.15
    np.testing.assert_allclose(
        mid.pose,
        [1.0 + DT * 0.15 * math.cos(h), 3.0 + DT * 0.15 * math.sin(h), 0.5 + DT * 0.6],
        atol=1e-15,
    )
    euler = EkfSlam(
        config=default_config(initial_pose=(1.0, 3.0, 0.5), motion_discretization="euler")
    )
    euler.predict(**start, **end)  # the end odometry is validated, then not used
    np.testing.assert_allclose(
        euler.pose,
        [1.0 + DT * 0.2 * math.cos(0.5), 3.0 + DT * 0.2 * math.sin(0.5), 0.5 + DT * 0.4],
        atol=1e-15,
    )


@pytest.mark.parametrize(
    ("end", "match"),
    [
        ({"end_speed_mps": 0.1}, "must be given together"),
        ({"end_speed_mps": math.nan, "end_yaw_rate_radps": 0.0}, "end_speed_mps must be finite"),
        (
            {"end_speed_mps": 0.1, "end_yaw_rate_radps": "0"},
            "end_yaw_rate_radps must be a real number",
        ),
    ],
)
def test_bad_end_odometry_raises_and_leaves_state_untouched(end: dict, match: str) -> None:
    slam = EkfSlam(config=default_config())
    x, p = slam.state, slam.covariance
    with pytest.raises(EkfSlamError, match=match):
        slam.predict(speed_mps=0.1, yaw_rate_radps=0.0, dt_s=DT, **end)
    np.testing.assert_array_equal(slam.state, x)
    np.testing.assert_array_equal(slam.covariance, p)


def test_monte_carlo_default_filter_is_consistent_on_its_own_model() -> None:
    """Default filter (odometry Q, midpoint, map management) on its own model.

    Truth: eq. 38 (midpoint) with the true input, the filter gets odometry samples with the
    noise it models at both interval ends.

    Checks over N runs of T steps: the N-run mean pose NEES inside the 95% chi2(3N)/N interval
    at >= 85% of the steps, a t-test on the N per-run time averages, and exactly the true
    landmarks mapped (no duplicates) in every run.  Note the odometry noise enters two
    successive intervals here (MA(1)); Q_k models it as white with the same long-run variance.
    """
    runs, steps = 30, 150
    landmarks = np.array([[3.0, 3.0], [0.2, 4.0], [2.8, 4.5], [0.5, 2.2], [1.0, 5.8], [3.0, 5.8]])
    config = default_config()
    rng = np.random.default_rng(20261214)
    nees = np.empty((runs, steps))
    mapped_ok = 0
    for run in range(runs):
        slam = EkfSlam(config=config)
        truth = np.array(config.initial_pose) + rng.normal(
            0.0, np.sqrt(config.initial_pose_cov_diag)
        )
        odo_prev, prev_true = None, (0.0, 0.0)  # prev_true is read once odo_prev is set
        for k in range(steps + 1):
            speed, yaw_rate = 0.3, 0.6 * math.sin(0.05 * k)
            odo = (
                speed + ODOM[0] * rng.standard_normal(),
                yaw_rate + ODOM[1] * rng.standard_normal(),
            )
            if odo_prev is not None:
                truth = motion_model(
                    truth,
                    speed_mps=0.5 * (speed + prev_true[0]),
                    yaw_rate_radps=0.5 * (yaw_rate + prev_true[1]),
                    dt_s=DT,
                    midpoint=True,
                )
                slam.predict(
                    speed_mps=odo_prev[0],
                    yaw_rate_radps=odo_prev[1],
                    dt_s=DT,
                    end_speed_mps=odo[0],
                    end_yaw_rate_radps=odo[1],
                )
            odo_prev, prev_true = odo, (speed, yaw_rate)
            obs = []
            for lm in landmarks:
                z = observation_model(truth, lm) + rng.normal(
                    0.0, np.sqrt(config.observation_noise_cov_diag)
                )
                obs.append(RangeBearing(range_m=float(z[0]), bearing_rad=float(z[1])))
            slam.update(obs)
            if k > 0:
                nees[run, k - 1] = slam.pose_nees(truth)
        mapped_ok += len(slam.landmarks) == len(landmarks) == slam.num_landmarks
    mean_nees = nees.mean(axis=0)
    lo, hi = chi2.ppf([0.025, 0.975], 3 * runs) / runs
    inside = float(np.mean((mean_nees >= lo) & (mean_nees <= hi)))
    per_run = nees.mean(axis=1)
    t_stat = (per_run.mean() - 3.0) / (per_run.std(ddof=1) / math.sqrt(runs))
    summary = (
        f"inside={inside:.3f} of [{lo:.2f}, {hi:.2f}], "
        f"time-avg={mean_nees.mean():.3f}, t={t_stat:.2f}"
    )
    assert inside >= 0.85, summary
    assert abs(t_stat) <= 2.05, summary  # t(0.975, 29) = 2.045
    assert mapped_ok == runs
