"""Map management of the EKF-SLAM core.

Tentative landmarks, confirmation after k sightings, removal of stale tentative ones, and
the fusion of two landmarks that are statistically one.
Checked against hand values and dense formulas written out here.
"""

from __future__ import annotations

import math

import numpy as np
import pytest

from rover_slam.filter import EkfSlam, RangeBearing
from rover_slam.models import observation_model
from rover_slam.settings import default_config


def see(slam: EkfSlam, *points: tuple[float, float]) -> list[RangeBearing]:
    """Noise-free observations of `points` from the filter's own pose."""
    out = []
    for p in points:
        r, b = observation_model(slam.pose, np.array(p))
        out.append(RangeBearing(range_m=float(r), bearing_rad=float(b)))
    return out


def test_landmark_is_published_after_k_sightings() -> None:
    slam = EkfSlam(config=default_config(confirm_sightings=3))
    for scan in range(1, 5):
        report = slam.update(see(slam, (2.0, 4.0)))
        assert slam.sightings == (scan,)
        assert len(slam.landmarks) == (1 if scan >= 3 else 0), scan
    assert report.associations == (0,) and report.merged == () and report.pruned == ()
    np.testing.assert_allclose(slam.landmarks, [[2.0, 4.0]], atol=1e-12)
    assert slam.landmark_covs.shape == (1, 2, 2)
    once = EkfSlam(config=default_config(confirm_sightings=1))
    once.update(see(once, (2.0, 4.0)))
    assert len(once.landmarks) == 1  # k = 1: the paper's behaviour, mapped at first sight


def test_published_map_keeps_only_confirmed_landmarks_in_index_order() -> None:
    slam = EkfSlam(config=default_config(confirm_sightings=2))
    slam.update(see(slam, (2.0, 4.0), (3.0, 1.5)))
    slam.update(see(slam, (2.0, 4.0), (0.0, 2.0)))  # (3.0, 1.5) not seen again, (0.0, 2.0) new
    assert slam.sightings == (2, 1, 1)
    np.testing.assert_allclose(slam.landmarks, [[2.0, 4.0]], atol=1e-12)
    slam.update(see(slam, (2.0, 4.0), (0.0, 2.0), (3.0, 1.5)))
    np.testing.assert_allclose(slam.landmarks, [[2.0, 4.0], [3.0, 1.5], [0.0, 2.0]], atol=1e-12)


def test_stale_tentative_landmark_is_removed_and_the_rest_reindexed() -> None:
    slam = EkfSlam(config=default_config(confirm_sightings=3, tentative_timeout_scans=4))
    slam.update(see(slam, (2.0, 4.0), (3.0, 1.5)))  # scan 1: both tentative, last seen 1
    rows = [0, 1, 2, 5, 6]
    keep_x, keep_p = slam.state[rows], slam.covariance[np.ix_(rows, rows)]
    for scan in range(2, 6):  # scans 2..5: only (3.0, 1.5) seen, (2.0, 4.0) unseen 4 scans: kept
        report = slam.update(see(slam, (3.0, 1.5)))
        assert report.pruned == () and slam.num_landmarks == 2, scan
    report = slam.update([])  # scan 6: an empty scan counts; unseen for 5 > 4 scans -> removed
    assert report.pruned == (0,) and slam.num_landmarks == 1 and slam.sightings == (5,)
    np.testing.assert_allclose(slam.state_landmarks, [[3.0, 1.5]], atol=1e-12)
    # marginalising a landmark out = dropping its rows and columns (nothing else changes)
    fresh = EkfSlam(config=default_config(confirm_sightings=3, tentative_timeout_scans=4))
    fresh.update(see(fresh, (2.0, 4.0), (3.0, 1.5)))
    fresh._remove_landmark(0)
    np.testing.assert_array_equal(fresh.state, keep_x)
    np.testing.assert_array_equal(fresh.covariance, keep_p)


def test_confirmed_and_known_id_landmarks_are_never_pruned() -> None:
    slam = EkfSlam(config=default_config(confirm_sightings=2, tentative_timeout_scans=1))
    slam.update(see(slam, (2.0, 4.0)))
    slam.update(see(slam, (2.0, 4.0)))
    slam.update(see(slam, (3.0, 1.5)), landmark_ids=[7])
    assert slam.sightings == (2, 2)  # an external id is a known identity: confirmed at once
    for _ in range(5):
        assert slam.update([]).pruned == ()
    assert len(slam.landmarks) == 2 and slam.external_id_map == {7: 1}


def _two_estimates_of_one_point() -> EkfSlam:
    """Return a filter holding the point (2, 4) twice (gates so tight its 2nd sighting is new)."""
    config = default_config(
        association_gate=1e-12,
        new_landmark_gate=1e-12,
        merge_gate=0.0,
        initial_pose_cov_diag=(1e-4, 1e-4, 1e-4),
    )
    slam = EkfSlam(config=config)
    slam.update([RangeBearing(range_m=math.hypot(1.0, 1.0), bearing_rad=math.pi / 4)])
    slam.predict(speed_mps=0.1, yaw_rate_radps=0.2, dt_s=0.09)
    slam.update(
        [RangeBearing(range_m=math.hypot(1.0, 1.0) + 0.004, bearing_rad=math.pi / 4 - 0.01)]
    )
    assert slam.num_landmarks == 2
    return slam


def test_merge_distance_is_the_mahalanobis_distance_of_the_difference() -> None:
    slam = _two_estimates_of_one_point()
    x, p = slam.state, slam.covariance
    h = np.zeros((2, x.size))
    h[:, 3:5], h[:, 5:7] = np.eye(2), -np.eye(2)
    delta = h @ x
    expected = float(delta @ np.linalg.solve(h @ p @ h.T, delta))
    d2 = slam.merge_distances_sq(1)
    assert d2[0] == pytest.approx(expected, rel=1e-9) and d2[1] == math.inf
    assert slam.merge_distances_sq(0)[1] == pytest.approx(expected, rel=1e-9)
    assert 0.0 < expected < 9.21  # the same point: inside chi2(2, 0.99)


def test_fusion_is_the_noise_free_constraint_update_then_marginalisation() -> None:
    slam = _two_estimates_of_one_point()
    x, p = slam.state, slam.covariance
    sightings = slam.sightings
    h = np.zeros((2, x.size))
    h[:, 3:5], h[:, 5:7] = np.eye(2), -np.eye(2)
    gain = p @ h.T @ np.linalg.inv(h @ p @ h.T)
    x_fused = x + gain @ (0.0 - h @ x)
    p_fused = p - gain @ h @ p
    keep = [0, 1, 2, 3, 4]
    slam._fuse(0, 1)
    np.testing.assert_allclose(slam.state, x_fused[keep], atol=1e-12)
    np.testing.assert_allclose(slam.covariance, p_fused[np.ix_(keep, keep)], atol=1e-15)
    np.testing.assert_allclose(x_fused[3:5], x_fused[5:7], atol=1e-12)  # the constraint holds
    assert slam.sightings == (sightings[0] + sightings[1],)
    # fused: at least as certain as either estimate
    assert np.all(np.linalg.eigvalsh(p[3:5, 3:5] - slam.covariance[3:5, 3:5]) >= -1e-18)


def test_a_duplicate_born_in_an_update_is_merged_in_the_same_update() -> None:
    config = default_config(
        association_gate=1e-12,
        new_landmark_gate=1e-12,
        merge_gate=9.21,
        initial_pose_cov_diag=(1e-4, 1e-4, 1e-4),
    )
    slam = EkfSlam(config=config)
    slam.update([RangeBearing(range_m=math.hypot(1.0, 1.0), bearing_rad=math.pi / 4)])
    report = slam.update(
        [RangeBearing(range_m=math.hypot(1.0, 1.0) + 0.004, bearing_rad=math.pi / 4 - 0.01)]
    )
    assert report.new_landmarks == (1,) and report.merged == ((0, 1),)
    assert slam.num_landmarks == 1 and slam.sightings == (2,)


def test_distinct_landmarks_close_together_are_not_merged() -> None:
    """0.15 m apart at 2 m range: with 1 cm / 1 deg noise their difference is >> 3 sigma."""
    slam = EkfSlam(config=default_config())
    rng = np.random.default_rng(4)
    pair = ((2.0, 4.0), (2.15, 4.0))
    for _ in range(30):
        obs = [
            RangeBearing(
                range_m=o.range_m + 0.01 * rng.standard_normal(),
                bearing_rad=o.bearing_rad + math.radians(1.0) * rng.standard_normal(),
            )
            for o in see(slam, *pair)
        ]
        report = slam.update(obs)
        assert report.merged == ()
        slam.predict(speed_mps=0.1, yaw_rate_radps=0.0, dt_s=0.09)
    assert len(slam.landmarks) == 2
    assert slam.merge_distances_sq(0)[1] > 100.0


def test_bad_index_and_bad_settings_raise_clear_errors() -> None:
    from rover_common.params import resolve
    from rover_slam.filter import EkfSlamError
    from rover_slam.settings import SLAM_SPECS, build_slam

    slam = EkfSlam(config=default_config())
    with pytest.raises(EkfSlamError, match="landmark index 0 out of range"):
        slam.merge_distances_sq(0)
    with pytest.raises(EkfSlamError, match="process_noise_model must be one of"):
        build_slam(resolve(SLAM_SPECS, {'process_noise_model': 'tabel3'}))
    with pytest.raises(EkfSlamError, match="model_error_std needs 3 numbers"):
        build_slam(resolve(SLAM_SPECS, {'model_error_std': [1e-4]}))
    built = build_slam(
        resolve(SLAM_SPECS, {'process_noise_model': 'table3', 'motion_discretization': 'euler'})
    )
    assert built.config.process_noise_model.value == 'table3'
    assert built.config.motion_discretization.value == 'euler'


# -- the stepper (one step of the graph's ekf_slam) -----------------------------------------
def test_stepper_predicts_over_the_stamp_difference_in_integer_ns() -> None:
    """Step k predicts over (t_k - t_k-1) / 1e9 with step k-1's and step k's odometry."""
    from rover_common.messages import Odometry
    from rover_slam.settings import default_values
    from rover_slam.stepper import build_slam_stepper
    from rover_slam.stepper import slam_step

    stepper = build_slam_stepper(default_values())
    twin = EkfSlam(config=default_config())
    obs = ((2.0, 0.3), (3.0, -0.4))
    stamps = (0, 90_000_000, 180_000_000, 315_000_000)  # the last interval is 0.135 s
    odometry = (Odometry(0.05, 0.0), Odometry(0.06, 0.1), Odometry(0.04, -0.1), Odometry(0.0, 0.0))
    previous = None
    for k, (t_ns, odo) in enumerate(zip(stamps, odometry)):
        out = stepper.step(t_ns, odo, obs)
        dt = 1.0 if k == 0 else (t_ns - stamps[k - 1]) / 1e9
        slam_step(twin, previous_odometry=previous, dt_s=dt, observations=obs, odometry=odo)
        previous = odo
        assert out.pose.pose == tuple(float(v) for v in twin.pose) and out.finite
        c = twin.pose_cov
        assert out.pose.cov == (c[0, 0], c[0, 1], c[0, 2], c[1, 1], c[1, 2], c[2, 2])
        assert out.landmarks == tuple((float(a), float(b)) for a, b in twin.landmarks)
    assert len(out.landmarks) == 2  # confirmed after 3 sightings


def test_stepper_rejects_an_old_stamp_and_a_late_configuration_change() -> None:
    """A stamp not after the last one raises and changes nothing; the filter is not live."""
    from rover_common.messages import Odometry
    from rover_slam.filter import EkfSlamError
    from rover_slam.settings import default_values
    from rover_slam.stepper import build_slam_stepper

    values = default_values()
    stepper = build_slam_stepper(values)
    stepper.reconfigure({**values, 'confirm_sightings': 1})  # before the first step: rebuilt
    assert stepper.slam.config.confirm_sightings == 1
    stepper.step(90_000_000, Odometry(0.05, 0.0), ())
    before = stepper.slam.state
    with pytest.raises(EkfSlamError, match='not after the previous'):
        stepper.step(90_000_000, Odometry(0.05, 0.0), ())
    np.testing.assert_array_equal(stepper.slam.state, before)
    stepper.reconfigure({**values, 'confirm_sightings': 1, 'max_detections_per_scan': 5})
    with pytest.raises(EkfSlamError, match='cannot change after the first step'):
        stepper.reconfigure(values)
    with pytest.raises(EkfSlamError, match='max_detections_per_scan must be an integer >= 0'):
        build_slam_stepper({**values, 'max_detections_per_scan': -1})
