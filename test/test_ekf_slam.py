"""EKF-SLAM core, paper eqs. 37-43 (rover_slam.models, association, landmark_map, filter).

Every test checks against something computed independently of the code under
test: central finite differences, filterpy's dense ExtendedKalmanFilter, the
dense state-augmentation formula, hand-built Mahalanobis distances, a seeded
Monte Carlo with chi-square bounds, or an instrumented covariance array.
"""

from __future__ import annotations

import math
import subprocess
import sys
from collections.abc import Callable

import numpy as np
import pytest
from filterpy.kalman import ExtendedKalmanFilter
from scipy.linalg import block_diag
from scipy.stats import chi2, poisson
from scipy.stats import t as student_t

from rover_common.angles import wrap_angle_slam as wrap_angle
from rover_slam.filter import EkfSlam, EkfSlamConfig, EkfSlamError, RangeBearing, UpdateReport
from rover_slam.models import (
    inverse_observation,
    inverse_observation_jacobians,
    motion_input_jacobian,
    motion_jacobian,
    motion_model,
    observation_jacobian,
    observation_model,
)
from rover_slam.settings import default_config

CFG = default_config()
# The paper's filter: Table III's fixed Q, eq. 38 as printed, no map management, gate 13.82.
CFG_T3 = default_config(
    process_noise_model="table3",
    motion_discretization="euler",
    new_landmark_gate=13.82,
    confirm_sightings=1,
    merge_gate=0.0,
)
R_OBS = np.diag(CFG.observation_noise_cov_diag)
Q_SYS = np.diag(CFG.system_noise_cov_diag)
LANDMARKS = np.array([[2.0, 4.0], [3.0, 1.5], [0.0, 2.0], [2.5, 3.0], [-0.5, 4.5]])


# --------------------------------------------------------------------------- helpers


def numeric_jacobian(
    fun: Callable[[np.ndarray], np.ndarray],
    at: np.ndarray,
    angle_rows: tuple[int, ...],
    eps: float = 1e-6,
) -> np.ndarray:
    """Central finite differences; output rows in angle_rows are differenced with wrapping."""
    at = np.asarray(at, dtype=float)
    columns = []
    for k in range(at.size):
        step = np.zeros_like(at)
        step[k] = eps
        diff = fun(at + step) - fun(at - step)
        for row in angle_rows:
            diff[row] = wrap_angle(float(diff[row]))
        columns.append(diff / (2.0 * eps))
    return np.column_stack(columns)


def scan(
    pose: np.ndarray, landmarks: np.ndarray, rng: np.random.Generator | None = None
) -> list[RangeBearing]:
    """Range-bearing observations of every landmark, optionally with the configured noise."""
    out = []
    for lm in landmarks:
        z = observation_model(pose, lm)
        if rng is not None:
            z = z + rng.normal(0.0, np.sqrt(CFG.observation_noise_cov_diag))
        out.append(RangeBearing(range_m=float(z[0]), bearing_rad=float(z[1])))
    return out


def mapped_slam(config: EkfSlamConfig = CFG) -> EkfSlam:
    """Filter that has mapped LANDMARKS (external ids 10..14) and then driven a little."""
    slam = EkfSlam(config=config)
    slam.update(scan(slam.pose, LANDMARKS), landmark_ids=list(range(10, 10 + len(LANDMARKS))))
    for _ in range(3):
        slam.predict(speed_mps=0.2, yaw_rate_radps=0.3, dt_s=0.09)
    return slam


def dense_h(slam: EkfSlam, index: int) -> np.ndarray:
    """Full (2, dim) observation Jacobian of landmark `index`, built densely."""
    h_pose, h_lm = observation_jacobian(slam.pose, slam.landmarks[index])
    h = np.zeros((2, slam.state.size))
    h[:, :3] = h_pose
    h[:, 3 + 2 * index : 5 + 2 * index] = h_lm
    return h


def dense_mahalanobis_sq(slam: EkfSlam, z: np.ndarray, index: int) -> float:
    h = dense_h(slam, index)
    s = h @ slam.covariance @ h.T + R_OBS
    nu = z - observation_model(slam.pose, slam.landmarks[index])
    nu[1] = wrap_angle(float(nu[1]))
    return float(nu @ np.linalg.solve(s, nu))


def observation_at_distance(slam: EkfSlam, index: int, d2: float) -> RangeBearing:
    """Return an observation of landmark `index` whose Mahalanobis d^2 is exactly d2."""
    h = dense_h(slam, index)
    chol = np.linalg.cholesky(h @ slam.covariance @ h.T + R_OBS)
    z = observation_model(slam.pose, slam.landmarks[index]) + chol @ (
        math.sqrt(d2) * np.array([0.6, 0.8])
    )
    return RangeBearing(range_m=float(z[0]), bearing_rad=float(z[1]))


def snapshot(slam: EkfSlam) -> tuple[np.ndarray, np.ndarray]:
    return slam.state, slam.covariance


def assert_unchanged(slam: EkfSlam, before: tuple[np.ndarray, np.ndarray]) -> None:
    np.testing.assert_array_equal(slam.state, before[0])
    np.testing.assert_array_equal(slam.covariance, before[1])


# ------------------------------------------------------------------- 1. models and Jacobians


@pytest.mark.parametrize(
    ("angle", "expected"),
    [
        (0.0, 0.0),
        (math.pi, math.pi),
        (-math.pi, math.pi),
        (3 * math.pi, math.pi),
        (-1e-17, -1e-17),
        (2 * math.pi + 0.1, 0.1),
        (-math.pi - 0.1, math.pi - 0.1),
    ],
)
def test_wrap_angle_range_is_half_open(angle: float, expected: float) -> None:
    wrapped = wrap_angle(angle)
    assert -math.pi < wrapped <= math.pi
    assert wrapped == pytest.approx(expected, abs=1e-12)


POSES = [
    np.array([1.0, 3.0, 0.3]),
    np.array([-2.0, 0.5, math.pi - 1e-4]),
    np.array([0.2, -1.0, -math.pi + 1e-4]),
]


@pytest.mark.parametrize("pose", POSES)
@pytest.mark.parametrize(("speed", "yaw_rate"), [(0.3, 0.5), (-0.2, -1.0)])
def test_motion_jacobian_matches_finite_differences(
    pose: np.ndarray, speed: float, yaw_rate: float
) -> None:
    kwargs = {"speed_mps": speed, "yaw_rate_radps": yaw_rate, "dt_s": 0.09}
    numeric = numeric_jacobian(lambda p: motion_model(p, **kwargs), pose, angle_rows=(2,))
    np.testing.assert_allclose(motion_jacobian(pose, **kwargs), numeric, atol=1e-8)
    # eq. 38 itself, written out by hand
    expected = pose + 0.09 * np.array(
        [speed * math.cos(pose[2]), speed * math.sin(pose[2]), yaw_rate]
    )
    expected[2] = wrap_angle(float(expected[2]))
    np.testing.assert_allclose(motion_model(pose, **kwargs), expected, atol=1e-15)


# landmark straight behind the rover: bearing right at the +-pi wrap
OBS_CASES = [
    (np.array([1.0, 3.0, 0.3]), np.array([2.5, 4.0])),
    (np.array([1.0, 3.0, 0.0]), np.array([-1.0, 3.0 + 1e-7])),
    (np.array([1.0, 3.0, 0.0]), np.array([-1.0, 3.0 - 1e-7])),
    (np.array([0.0, 0.0, math.pi - 1e-5]), np.array([0.5, -0.3])),
]


@pytest.mark.parametrize(("pose", "landmark"), OBS_CASES)
def test_observation_jacobians_match_finite_differences(
    pose: np.ndarray, landmark: np.ndarray
) -> None:
    h_pose, h_lm = observation_jacobian(pose, landmark)
    np.testing.assert_allclose(
        h_pose,
        numeric_jacobian(lambda p: observation_model(p, landmark), pose, angle_rows=(1,)),
        atol=1e-6,
    )
    np.testing.assert_allclose(
        h_lm,
        numeric_jacobian(lambda lm: observation_model(pose, lm), landmark, angle_rows=(1,)),
        atol=1e-6,
    )
    z = observation_model(pose, landmark)
    assert -math.pi < z[1] <= math.pi
    assert z[0] == pytest.approx(math.dist(pose[:2], landmark))


@pytest.mark.parametrize("pose", POSES)
@pytest.mark.parametrize(
    "z", [np.array([1.5, 0.4]), np.array([0.7, math.pi - 1e-6]), np.array([2.0, -math.pi + 1e-6])]
)
def test_inverse_observation_jacobians_and_round_trip(pose: np.ndarray, z: np.ndarray) -> None:
    g_pose, g_obs = inverse_observation_jacobians(pose, z)
    np.testing.assert_allclose(
        g_pose,
        numeric_jacobian(lambda p: inverse_observation(p, z), pose, angle_rows=()),
        atol=1e-8,
    )
    np.testing.assert_allclose(
        g_obs,
        numeric_jacobian(lambda zz: inverse_observation(pose, zz), z, angle_rows=()),
        atol=1e-8,
    )
    back = observation_model(pose, inverse_observation(pose, z))
    assert back[0] == pytest.approx(z[0], abs=1e-12)
    assert wrap_angle(float(back[1] - z[1])) == pytest.approx(0.0, abs=1e-12)


# ------------------------------------------------------------------- 2. against filterpy (dense)


def test_sparse_sequential_update_equals_filterpy_dense_update() -> None:
    """The standard EKF (H at the current estimate) is filterpy's update."""
    slam = mapped_slam(default_config(linearization="current"))
    dim = slam.state.size
    ekf = ExtendedKalmanFilter(dim_x=dim, dim_z=2)
    ekf.x, ekf.P, ekf.R = slam.state, slam.covariance, R_OBS.copy()

    def bearing_wrapped_residual(a: np.ndarray, b: np.ndarray) -> np.ndarray:
        out = np.asarray(a, dtype=float) - b
        out[1] = wrap_angle(float(out[1]))
        return out

    rng = np.random.default_rng(7)
    truth = slam.pose + np.array([0.01, -0.01, 0.01])
    observed = [3, 1]  # two landmarks in one scan -> two sequential updates
    z_list = scan(truth, LANDMARKS[observed], rng)
    report = slam.update(z_list, landmark_ids=[10 + i for i in observed])
    assert report.associations == tuple(observed)

    for index, obs in zip(observed, z_list):

        def h_dense(x: np.ndarray, index: int = index) -> np.ndarray:
            h = np.zeros((2, dim))
            h_pose, h_lm = observation_jacobian(x[:3], x[3 + 2 * index : 5 + 2 * index])
            h[:, :3], h[:, 3 + 2 * index : 5 + 2 * index] = h_pose, h_lm
            return h

        ekf.update(
            np.array([obs.range_m, obs.bearing_rad]),
            HJacobian=h_dense,
            Hx=lambda x, index=index: observation_model(x[:3], x[3 + 2 * index : 5 + 2 * index]),
            residual=bearing_wrapped_residual,
        )
    np.testing.assert_allclose(slam.state, ekf.x, rtol=0, atol=1e-12)
    np.testing.assert_allclose(slam.covariance, ekf.P, rtol=0, atol=1e-13)
    assert np.abs(slam.state - mapped_slam().state).max() > 1e-4  # the update did move the state


def test_first_estimates_jacobians_hand_values() -> None:
    """FEJ (the default): F from the previous prediction, H at the first estimates.

    After an update has moved the pose (p_k|k != p_k|k-1), the next prediction's F has the
    position column J (p_k+1|k - p_k|k-1); the next update's S = H P H^T + R has H at the
    landmark's first estimate and the predicted position, its innovation the current estimate.
    Both are recomputed densely; the standard EKF's differ.
    """
    fej, std = mapped_slam(), mapped_slam(default_config(linearization="current"))
    assert fej.config.linearization.value == "first_estimates"
    first = fej.landmarks.copy()
    prior = fej.pose.copy()   # p_k|k-1
    rng = np.random.default_rng(3)
    truth = fej.pose + np.array([0.01, -0.01, 0.01])
    z0 = scan(truth, LANDMARKS[[1]], rng)
    for f in (fej, std):
        f.update(z0, landmark_ids=[11])   # moves the pose and landmark 1
    assert np.abs(fej.pose - prior).max() > 1e-5   # the update moved p_k|k off p_k|k-1
    u = {"speed_mps": 0.2, "yaw_rate_radps": 0.3, "dt_s": 0.09}
    q = fej.process_noise(**u)
    p_before = fej.covariance
    fej.predict(**u)
    d = fej.pose[:2] - prior[:2]   # p_k+1|k - p_k|k-1
    f_mat = np.eye(3)
    f_mat[0, 2], f_mat[1, 2] = -d[1], d[0]
    np.testing.assert_allclose(fej.covariance[:3, :3], f_mat @ p_before[:3, :3] @ f_mat.T + q,
                               rtol=0, atol=1e-15)
    std.predict(**u)
    assert not np.allclose(fej.covariance[:3, :3], std.covariance[:3, :3], rtol=0, atol=1e-12)
    x, p = fej.state, fej.covariance
    z = scan(truth, LANDMARKS[[1]], rng)[0]
    h_pose, h_lm = observation_jacobian(fej.pose, first[1])   # p_k+1|k, first estimate
    h = np.zeros((2, x.size))
    h[:, :3], h[:, 5:7] = h_pose, h_lm
    nu = np.array([z.range_m, z.bearing_rad]) - observation_model(x[:3], x[5:7])
    nu[1] = wrap_angle(float(nu[1]))
    expected = nu @ np.linalg.solve(h @ p @ h.T + R_OBS, nu)
    assert fej.update([z], landmark_ids=[11]).nis[0] == pytest.approx(expected, rel=1e-9)
    assert np.abs(x[5:7] - first[1]).max() > 1e-4   # the landmark had moved: H differs


@pytest.mark.parametrize("config", [CFG, CFG_T3], ids=["odometry_midpoint", "table3_euler"])
def test_sparse_predict_equals_filterpy_dense_predict_and_touches_only_pose(
    config: EkfSlamConfig,
) -> None:
    slam = mapped_slam(config)
    dim = slam.state.size
    start = {"speed_mps": 0.25, "yaw_rate_radps": -0.4}
    end = {"end_speed_mps": 0.21, "end_yaw_rate_radps": -0.6}
    midpoint = config.motion_discretization.value == "midpoint"
    # the interval's input: the mean of both ends (midpoint) or the start (eq. 38 as printed)
    kwargs = {
        "speed_mps": 0.23 if midpoint else 0.25,
        "yaw_rate_radps": -0.5 if midpoint else -0.4,
        "dt_s": 0.09,
        "midpoint": midpoint,
    }
    before_x, before_p = snapshot(slam)
    if config.process_noise_model.value == "table3":
        q = Q_SYS
    else:  # G_u diag(sigma^2) G_u^T + floor, written out densely here
        g_u = motion_input_jacobian(before_x[:3], **kwargs)
        h = before_x[2] + (0.5 * 0.09 * kwargs["yaw_rate_radps"] if midpoint else 0.0)
        rot = np.array([[math.cos(h), -math.sin(h)], [math.sin(h), math.cos(h)]])
        floor = (
            block_diag(
                rot @ np.diag(np.square(config.model_error_std[:2])) @ rot.T,
                config.model_error_std[2] ** 2,
            )
            * 0.09
        )
        q = g_u @ np.diag(np.square(config.odometry_noise_std)) @ g_u.T + floor

    ekf = ExtendedKalmanFilter(dim_x=dim, dim_z=2)
    ekf.x, ekf.P = before_x.copy(), before_p.copy()
    ekf.F = block_diag(
        motion_jacobian(before_x[:3], **kwargs), np.eye(dim - 3)
    )  # eq. 43: landmarks static
    ekf.Q = block_diag(q, np.zeros((dim - 3, dim - 3)))
    ekf.predict()

    slam.predict(**start, **end, dt_s=0.09)
    np.testing.assert_allclose(slam.covariance, ekf.P, rtol=0, atol=1e-15)
    np.testing.assert_allclose(slam.pose, motion_model(before_x[:3], **kwargs), atol=1e-15)
    np.testing.assert_array_equal(slam.state[3:], before_x[3:])
    np.testing.assert_array_equal(slam.covariance[3:, 3:], before_p[3:, 3:])
    np.testing.assert_array_equal(slam.covariance, slam.covariance.T)


def test_new_landmark_has_full_cross_covariance_of_dense_augmentation() -> None:
    slam = mapped_slam()
    x, p = snapshot(slam)
    dim = x.size
    z = np.array([2.2, -2.5])
    report = slam.update([RangeBearing(range_m=z[0], bearing_rad=z[1])])
    assert report.new_landmarks == (len(LANDMARKS),) and report.associations == (len(LANDMARKS),)

    # Dense augmentation y = [x; g(pose, z)], Cov(y) = J blockdiag(P, R) J^T
    g_pose, g_obs = inverse_observation_jacobians(x[:3], z)
    jac = np.zeros((dim + 2, dim + 2))
    jac[:dim, :dim] = np.eye(dim)
    jac[dim:, :3] = g_pose
    jac[dim:, dim:] = g_obs
    expected = jac @ block_diag(p, R_OBS) @ jac.T
    np.testing.assert_allclose(slam.covariance, expected, rtol=0, atol=1e-15)
    np.testing.assert_allclose(slam.state_landmarks[-1], inverse_observation(x[:3], z), atol=1e-15)
    np.testing.assert_allclose(slam.state_landmark_covs[-1], expected[dim:, dim:], atol=1e-15)


# --------------------------------------------------------------------------- 3. data association


def test_known_ids_map_a_shuffled_noisy_scan_to_the_right_landmarks() -> None:
    slam = mapped_slam()
    rng = np.random.default_rng(3)
    order = [4, 0, 3, 1, 2]
    truth = slam.pose
    report = slam.update(scan(truth, LANDMARKS[order], rng), landmark_ids=[10 + i for i in order])
    assert report.associations == tuple(order)
    assert report.new_landmarks == () and report.rejected == 0 and len(report.nis) == 5
    assert slam.external_id_map == {10 + i: i for i in range(5)}
    # a new id creates a new landmark; its index is registered for that id
    report = slam.update([RangeBearing(range_m=1.0, bearing_rad=0.0)], landmark_ids=[99])
    assert report.new_landmarks == (5,) and slam.external_id_map[99] == 5


def test_unknown_ids_map_a_shuffled_noisy_scan_to_the_right_landmarks() -> None:
    slam = EkfSlam(config=CFG)
    first = slam.update(scan(slam.pose, LANDMARKS))
    assert first.new_landmarks == tuple(range(5)) and first.associations == tuple(range(5))
    np.testing.assert_allclose(slam.state_landmarks, LANDMARKS, atol=1e-12)  # noise-free scan
    assert slam.landmarks.shape == (0, 2) and slam.sightings == (1,) * 5  # tentative: 1 sighting
    rng = np.random.default_rng(11)
    for step in range(20):
        slam.predict(speed_mps=0.2, yaw_rate_radps=0.2, dt_s=0.09)
        order = rng.permutation(5)
        truth = slam.pose  # truth = prediction, observations carry the configured noise
        report = slam.update(scan(truth, LANDMARKS[order], rng))
        assert report.associations == tuple(order.tolist()), f"step {step}"
        assert report.new_landmarks == () and report.rejected == 0
        assert len(slam.landmarks) == (5 if step >= 1 else 0)  # confirmed at the 3rd sighting
    assert slam.num_landmarks == 5


def test_far_observation_creates_a_new_landmark() -> None:
    slam = mapped_slam()
    report = slam.update(scan(slam.pose, np.array([[6.0, 6.0]])))
    assert report.new_landmarks == (5,) and report.associations == (5,) and report.nis == ()
    np.testing.assert_allclose(slam.state_landmarks[5], [6.0, 6.0], atol=1e-9)


@pytest.mark.parametrize(
    ("d2", "outcome"),
    [
        (CFG.association_gate - 0.5, "match"),
        (11.0, "reject"),
        (CFG.new_landmark_gate + 1.0, "new"),
    ],
)
def test_gates_classify_by_mahalanobis_distance(d2: float, outcome: str) -> None:
    slam = mapped_slam()
    obs = observation_at_distance(slam, 3, d2)
    assert dense_mahalanobis_sq(
        slam, np.array([obs.range_m, obs.bearing_rad]), 3
    ) == pytest.approx(d2)
    before = snapshot(slam)
    report = slam.update([obs])
    if outcome == "match":
        assert report.associations == (3,) and report.rejected == 0
        assert report.nis[0] == pytest.approx(d2)
    elif outcome == "reject":
        assert report == UpdateReport(associations=(None,), new_landmarks=(), nis=(), rejected=1)
        assert_unchanged(slam, before)
    else:
        assert report.associations == (5,) and report.new_landmarks == (5,)


def test_two_observations_cannot_take_the_same_landmark_nearest_wins() -> None:
    slam = mapped_slam()
    far = observation_at_distance(slam, 3, 6.0)
    near = observation_at_distance(slam, 3, 1.0)
    report = slam.update([far, near])
    assert report.associations == (None, 3)
    assert report.rejected == 1 and report.new_landmarks == () and slam.num_landmarks == 5
    assert report.nis == (pytest.approx(1.0),)


def test_one_new_landmark_seen_twice_in_one_scan_is_created_once() -> None:
    slam = mapped_slam()
    twice = scan(slam.pose, np.array([[6.0, 6.0], [6.0, 6.0 + 1e-4]]))
    report = slam.update(twice)
    assert (
        report.new_landmarks == (5,) and report.associations == (5, None) and report.rejected == 1
    )


def test_full_map_discards_new_landmarks() -> None:
    slam = EkfSlam(config=default_config(max_landmarks=3))
    report = slam.update(scan(slam.pose, LANDMARKS))
    assert report.new_landmarks == (0, 1, 2) and report.associations == (0, 1, 2, None, None)
    assert report.discarded_map_full == 2 and slam.num_landmarks == 3


# --------------------------------------------------------------------------- 4. consistency


def test_monte_carlo_pose_nees_is_consistent() -> None:
    """Seeded Monte Carlo of the paper's filter (CFG_T3), unknown correspondences.

    Truth from the filter's own model.

    Truth: x0 ~ N(initial_pose, P0), eq. 38 plus N(0, Q_sys) per step, eqs. 39-40 plus N(0, R_obs).
    Checks (N runs, T steps):
    * N-run mean pose NEES inside the two-sided 95% interval chi2(3N)/N at >= 90% of the steps;
    * its time average inside the same interval.  The textbook chi2(3NT)/(NT) bound assumes
      independent steps; pose errors here are strongly time-correlated (the map error persists),
      so a consistent filter misses it most of the time (over 20 seeds the time average had a
      standard deviation of 0.27 against that bound's half-width of 0.07);
    * a t-test on the N independent per-run time averages: |mean - 3| <= t(0.975, N-1) * SE;
    * landmarks created beyond the true ones: for a consistent filter an observation of a mapped
      landmark exceeds the new-landmark gate g with probability exp(-g / 2) (chi2, 2 dof), so the
      count must lie in the Poisson 99.9% interval around exp(-g / 2) * (number of observations).
    Over 20 seeds the checks passed in 70% / 100% / 90% / 100% of the seeds (the first is the
    weakest: the step-to-step correlation makes whole runs sit high or low).  Power, seeds 0 and
    1: a filter with R_obs/2, Q_sys/2 or 2 R_obs fails the checks; 2 Q_sys passes (pose NEES is
    insensitive to a pessimistic Q_sys when the map pins the pose).
    """
    runs, steps, dt_s = 40, 120, 0.09
    # around the route (1, 3) -> loop -> (2, 5.2), at least ~0.6 m from it
    landmarks = np.array([[3.0, 3.0], [0.2, 4.0], [2.8, 4.5], [0.5, 2.2], [1.0, 5.8], [3.0, 5.8]])
    rng = np.random.default_rng(20240611)
    nees = np.empty((runs, steps))
    spurious = 0
    sd_sys = np.sqrt(CFG_T3.system_noise_cov_diag)
    for run in range(runs):
        slam = EkfSlam(config=CFG_T3)
        truth = np.array(CFG_T3.initial_pose) + rng.normal(
            0.0, np.sqrt(CFG_T3.initial_pose_cov_diag)
        )
        slam.update(scan(truth, landmarks, rng))
        for k in range(steps):
            speed, yaw_rate = 0.3, 0.6 * math.sin(0.05 * k)
            truth = motion_model(
                truth, speed_mps=speed, yaw_rate_radps=yaw_rate, dt_s=dt_s
            ) + rng.normal(0, sd_sys)
            truth[2] = wrap_angle(float(truth[2]))
            slam.predict(speed_mps=speed, yaw_rate_radps=yaw_rate, dt_s=dt_s)
            slam.update(scan(truth, landmarks, rng))
            nees[run, k] = slam.pose_nees(truth)
        spurious += slam.num_landmarks - len(landmarks)
    mean_nees = nees.mean(axis=0)
    lo, hi = chi2.ppf([0.025, 0.975], 3 * runs) / runs
    inside = float(np.mean((mean_nees >= lo) & (mean_nees <= hi)))
    per_run = nees.mean(axis=1)
    t_stat = (per_run.mean() - 3.0) / (per_run.std(ddof=1) / math.sqrt(runs))
    expected_spurious = math.exp(-CFG_T3.new_landmark_gate / 2.0) * runs * steps * len(landmarks)
    spurious_lo, spurious_hi = poisson.ppf([0.0005, 0.9995], expected_spurious)
    summary = (
        f"inside={inside:.3f} of [{lo:.2f}, {hi:.2f}], time-avg={mean_nees.mean():.3f}, "
        f"t={t_stat:.2f}, "
        f"spurious={spurious} (expected {expected_spurious:.1f})"
    )
    assert inside >= 0.90, summary
    assert lo <= mean_nees.mean() <= hi, summary
    assert abs(t_stat) <= student_t.ppf(0.975, runs - 1), summary
    assert spurious_lo <= spurious <= spurious_hi, summary


# --------------------------------------------------------------------------- 5. bad input


@pytest.mark.parametrize(
    ("kwargs", "match"),
    [
        (
            {"system_noise_cov_diag": (1e-4, -1e-4, 1e-4)},
            "system_noise_cov_diag\\[1\\] must be a positive variance",
        ),
        (
            {"observation_noise_cov_diag": (0.0, 1e-4)},
            "observation_noise_cov_diag\\[0\\] must be a positive",
        ),
        ({"observation_noise_cov_diag": (1e-4, 1e-4, 1e-4)}, "tuple of 2 variances"),
        ({"initial_pose_cov_diag": (1e-6, math.nan, 1e-6)}, "must be finite"),
        ({"initial_pose": (1.0, math.inf, 0.0)}, "initial_pose\\[1\\] must be finite"),
        ({"initial_pose": (1.0, 3.0)}, "initial_pose must be a tuple"),
        ({"association_gate": 50.0}, "new_landmark_gate .* must be >= association_gate"),
        ({"process_noise_model": "fixed"}, "process_noise_model must be one of 'odometry'"),
        ({"motion_discretization": "rk4"}, "motion_discretization must be one of 'midpoint'"),
        (
            {"odometry_noise_std": (0.002, -0.005)},
            "odometry_noise_std\\[1\\] must be a standard deviation >= 0",
        ),
        ({"odometry_noise_std": (0.002,)}, "odometry_noise_std must be a tuple of 2"),
        ({"model_error_std": (0.0, math.inf, 0.0)}, "model_error_std\\[1\\] must be finite"),
        ({"confirm_sightings": 0}, "confirm_sightings must be an integer >= 1"),
        ({"tentative_timeout_scans": 2.5}, "tentative_timeout_scans must be an integer >= 1"),
        ({"merge_gate": -1.0}, "merge_gate must be >= 0"),
        ({"association_gate": -1.0}, "association_gate must be > 0"),
        ({"max_landmarks": 0}, "max_landmarks must be a positive integer"),
        ({"max_landmarks": True}, "max_landmarks must be a positive integer"),
    ],
)
def test_bad_config_raises(kwargs: dict[str, object], match: str) -> None:
    with pytest.raises(EkfSlamError, match=match):
        default_config(**kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize(
    ("range_m", "bearing_rad", "match"),
    [
        (math.nan, 0.0, "range_m must be finite"),
        (1.0, math.inf, "bearing_rad must be finite"),
        (0.0, 0.0, "range_m must be > 0"),
        (-1.0, 0.0, "range_m must be > 0"),
        ("1", 0.0, "must be a real number"),
    ],
)
def test_bad_range_bearing_raises(range_m: object, bearing_rad: object, match: str) -> None:
    with pytest.raises(EkfSlamError, match=match):
        RangeBearing(range_m=range_m, bearing_rad=bearing_rad)  # type: ignore[arg-type]


def _tampered(range_m: float, bearing_rad: float) -> RangeBearing:
    """Return a RangeBearing whose validation was bypassed (built with object.__setattr__)."""
    obs = RangeBearing(range_m=1.0, bearing_rad=0.0)
    object.__setattr__(obs, "range_m", range_m)
    object.__setattr__(obs, "bearing_rad", bearing_rad)
    return obs


@pytest.mark.parametrize(
    ("call", "match"),
    [
        (
            lambda s: s.update(
                [RangeBearing(range_m=1.0, bearing_rad=0.1), _tampered(math.nan, 0.0)]
            ),
            "observations\\[1\\].range_m must be finite",
        ),
        (
            lambda s: s.update([_tampered(1.0, -math.inf)]),
            "observations\\[0\\].bearing_rad must be finite",
        ),
        (lambda s: s.update([(1.0, 0.0)]), "observations\\[0\\] must be a RangeBearing"),
        (lambda s: s.update(np.array([[1.0, 0.0]])), "observations must be a sequence"),
        (
            lambda s: s.update(scan(s.pose, LANDMARKS[:2]), landmark_ids=[10]),
            "1 entries for 2 observations",
        ),
        (lambda s: s.update(scan(s.pose, LANDMARKS[:2]), landmark_ids=[10, 10]), "duplicates"),
        (
            lambda s: s.update(scan(s.pose, LANDMARKS[:1]), landmark_ids=[True]),
            "landmark_ids\\[0\\] must be an int",
        ),
        (lambda s: s.predict(speed_mps=0.1, yaw_rate_radps=0.0, dt_s=0.0), "dt_s must be > 0"),
        (lambda s: s.predict(speed_mps=0.1, yaw_rate_radps=0.0, dt_s=-0.09), "dt_s must be > 0"),
        (
            lambda s: s.predict(speed_mps=math.nan, yaw_rate_radps=0.0, dt_s=0.09),
            "speed_mps must be finite",
        ),
        (
            lambda s: s.predict(speed_mps=0.1, yaw_rate_radps=math.inf, dt_s=0.09),
            "yaw_rate_radps must be finite",
        ),
        (lambda s: s.pose_nees([1.0, 3.0]), "true_pose must have shape \\(3,\\)"),
    ],
)
def test_bad_input_raises_and_leaves_state_untouched(
    call: Callable[[EkfSlam], object], match: str
) -> None:
    slam = mapped_slam()
    before = snapshot(slam)
    ids_before = slam.external_id_map
    with pytest.raises(EkfSlamError, match=match):
        call(slam)
    assert_unchanged(slam, before)
    assert slam.external_id_map == ids_before


def test_model_functions_reject_wrong_shapes() -> None:
    with pytest.raises(EkfSlamError, match="pose must have shape \\(3,\\)"):
        observation_model([1.0, 2.0], [0.0, 0.0])
    with pytest.raises(EkfSlamError, match="landmark must have shape \\(2,\\)"):
        observation_jacobian([1.0, 2.0, 0.0], [[0.0, 0.0]])
    with pytest.raises(EkfSlamError, match="observation must be finite"):
        inverse_observation([1.0, 2.0, 0.0], [math.nan, 0.0])
    with pytest.raises(EkfSlamError, match="dt_s must be > 0"):
        motion_model([1.0, 2.0, 0.0], speed_mps=0.1, yaw_rate_radps=0.0, dt_s=0.0)
    with pytest.raises(EkfSlamError, match="config must be an EkfSlamConfig"):
        EkfSlam(config={})  # type: ignore[arg-type]


def test_empty_observation_list_is_a_no_op() -> None:
    slam = mapped_slam()
    before = snapshot(slam)
    assert slam.update([]) == UpdateReport(associations=(), new_landmarks=(), nis=(), rejected=0)
    assert slam.update([], landmark_ids=[]) == UpdateReport(
        associations=(), new_landmarks=(), nis=(), rejected=0
    )
    assert_unchanged(slam, before)


def test_accessors_return_copies_and_pose_nees_wraps_heading() -> None:
    config = default_config(
        initial_pose=(0.0, 0.0, math.pi - 0.01), initial_pose_cov_diag=(1e-2, 1e-2, 1e-2)
    )
    slam = EkfSlam(config=config)
    slam.pose[0] = 99.0
    slam.covariance[0, 0] = 99.0
    assert slam.pose[0] == 0.0 and slam.pose_cov[0, 0] == 1e-2
    assert slam.landmarks.shape == (0, 2) and slam.landmark_covs.shape == (0, 2, 2)
    # heading error across the wrap is 0.02 rad, not 2 pi - 0.02
    assert slam.pose_nees([0.1, 0.0, -math.pi + 0.01]) == pytest.approx((0.1**2 + 0.02**2) / 1e-2)


# --------------------------------------------------------------------------- 6. O(n^2) structure


def test_update_and_predict_never_contract_over_the_full_state_dimension() -> None:
    """Instrument P: every matrix product computed from it is logged with operand shapes.

    A dense H (2, dim), a dense F (dim, dim) or a Joseph-form (I - K H) product would show up as a
    matmul whose inner (contracted) dimension is dim; the sparse implementation contracts over at
    most the 5 non-zero columns of H (3 for F).
    """
    log: list[tuple[tuple[int, ...], tuple[int, ...]]] = []

    class Tracked(np.ndarray):
        def __array_ufunc__(self, ufunc, method, *inputs, **kwargs):  # type: ignore[no-untyped-def]
            if ufunc is np.matmul:
                log.append((np.shape(inputs[0]), np.shape(inputs[1])))
            plain = [i.view(np.ndarray) if isinstance(i, Tracked) else i for i in inputs]
            outs = kwargs.get("out")
            if outs is not None:
                kwargs["out"] = tuple(
                    o.view(np.ndarray) if isinstance(o, Tracked) else o for o in outs
                )
            result = getattr(ufunc, method)(*plain, **kwargs)
            if outs is not None:
                return outs[0] if len(outs) == 1 else outs
            return result.view(Tracked) if isinstance(result, np.ndarray) else result

    rng = np.random.default_rng(5)
    many = np.column_stack([rng.uniform(-5, 5, 60), rng.uniform(-5, 5, 60)]) + [1.0, 3.0]
    slam = EkfSlam(config=CFG)
    slam.update(scan(slam.pose, many), landmark_ids=list(range(60)))
    slam.predict(speed_mps=0.2, yaw_rate_radps=0.1, dt_s=0.09)
    dim = slam.state.size
    slam._P = slam._P.view(Tracked)  # white-box: instrument the covariance

    slam.predict(speed_mps=0.2, yaw_rate_radps=0.1, dt_s=0.09)
    slam.update(scan(slam.pose, many[:8], rng))  # unknown correspondences: gating + 8 updates
    slam.update(scan(slam.pose, many[8:16], rng), landmark_ids=list(range(8, 16)))

    assert log, "instrumentation saw no products"
    assert max(a[-1] for a, _ in log) <= 5, log
    # the only (dim, dim) product is the rank-2 downdate K S K^T, once per associated observation
    downdates = [(a, b) for a, b in log if a[0] == dim and b[-1] == dim]
    assert len(downdates) == 16 and all(a == (dim, 2) for a, _ in downdates)


def test_core_imports_neither_rclpy_nor_filterpy() -> None:
    code = (
        "import sys, rover_slam.filter; print(sorted({'rclpy', 'filterpy'} & set(sys.modules)))"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True)
    assert out.stdout.strip() == "[]"
