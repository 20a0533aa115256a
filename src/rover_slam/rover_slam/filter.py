"""The EKF-SLAM filter (paper section III-C, eqs. 37-43): pure numpy, no ROS.

:class:`EkfSlam` holds the state ``x = [x, y, psi, x_1, y_1, ..., x_n, y_n]`` and its
covariance; :meth:`EkfSlam.predict` (eqs. 37-38, 43) moves the pose rows only, O(n);
:meth:`EkfSlam.update` (eqs. 39-40) associates the observations
(``rover_slam.association``), applies them one at a time with a sparse H
(``rover_slam.models``), adds new landmarks and manages the map
(``rover_slam.landmark_map``). Every bad input raises :class:`EkfSlamError` before the state
is touched. The design, and why filterpy is the tests' reference and not the runtime, is in
docs/design.md.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from rover_common.angles import wrap_angle_slam
from rover_slam.association import associate, check_gates, mahalanobis_sq, validate_ids
from rover_slam.iterated import iterated_update
from rover_slam.landmark_map import (
    LandmarkBook,
    augment,
    check_map_management,
    closest_pair,
    fuse,
    merge_distances,
    remove,
)
from rover_slam.models import (
    LANDMARK_DIM,
    POSE_DIM,
    EkfSlamError,
    FloatArray,
    Linearization,
    MotionDiscretization,
    ProcessNoiseModel,
    RangeBearing,
    apply_correction,
    check_noise,
    finite_float,
    finite_vector,
    motion_increments,
    nis,
    odometry_process_noise,
    positive_diag,
    sparse_innovation,
    travel_heading,
    validate_observations,
)

__all__ = ["EkfSlam", "EkfSlamConfig", "EkfSlamError", "RangeBearing", "UpdateReport"]


@dataclass(frozen=True, kw_only=True)
class EkfSlamConfig:
    """EKF-SLAM parameters (Table III noise, gates, map size); validated on construction.

    Every field is required: the defaults are those of ``rover_slam.settings.SLAM_SPECS``
    (``default_config()`` builds them), defined there once.
    """

    # Which Q_k the prediction adds (eq. 37): ODOMETRY (ours) or TABLE3 (the paper's Q_sys).
    process_noise_model: ProcessNoiseModel
    # How eq. 38 integrates the odometry over an interval: MIDPOINT (ours) or EULER (paper).
    motion_discretization: MotionDiscretization
    # Where F and H are evaluated: FIRST_ESTIMATES (ours, FEJ) or CURRENT (standard EKF).
    linearization: Linearization
    # Linearisations per range/bearing update: 1 = the EKF (paper); > 1 = the iterated EKF
    # (ours, rover_slam.iterated; needs linearization CURRENT, FEJ fixes H at first estimates).
    update_iterations: int
    # TABLE3 profile: per-step pose noise Q_sys diag (m^2, m^2, rad^2), paper Table III.
    system_noise_cov_diag: tuple[float, float, float]
    # ODOMETRY profile (ours): the filter's model of the odometry noise, sigma_V (m/s) and
    # sigma_omega (rad/s); by default equal to the simulator's odom_*_std.
    odometry_noise_std: tuple[float, float]
    # ODOMETRY profile (ours): model-error floor, white in continuous time, in the body frame:
    # along-track m/sqrt(s), cross-track m/sqrt(s), heading rad/sqrt(s); Q_floor = diag^2 * dt
    # rotated into the map frame.  Sized from the measured error of eq. 38 (docs/design.md).
    model_error_std: tuple[float, float, float]
    # Observation noise R_obs diag: range m^2, bearing rad^2 (Table III, read per NOTES.md).
    observation_noise_cov_diag: tuple[float, float]
    initial_pose: tuple[float, float, float]  # x m, y m, psi rad
    initial_pose_cov_diag: tuple[float, float, float]  # m^2, m^2, rad^2
    association_gate: float  # match if Mahalanobis d^2 <= this
    new_landmark_gate: float  # new landmark only if min d^2 > this
    max_landmarks: int
    # Map management (ours): a landmark is tentative until it has been sighted this many times
    # (its creation counts); only confirmed landmarks are in `landmarks`.  1 = confirm at once.
    confirm_sightings: int
    # A tentative landmark not sighted for more than this many scans is removed from the state.
    tentative_timeout_scans: int
    # Two landmarks whose difference has Mahalanobis d^2 <= this (joint covariance) are one:
    # they are fused (constraint l_i = l_j) and the newer is removed.  0 = never.
    merge_gate: float

    def __post_init__(self) -> None:
        set_field = object.__setattr__
        noise = check_noise(
            process_noise_model=self.process_noise_model,
            motion_discretization=self.motion_discretization,
            odometry_noise_std=self.odometry_noise_std,
            model_error_std=self.model_error_std,
            system_noise_cov_diag=self.system_noise_cov_diag,
            observation_noise_cov_diag=self.observation_noise_cov_diag,
        )
        for name, value in noise.items():
            set_field(self, name, value)
        try:
            set_field(self, "linearization", Linearization(self.linearization))
        except ValueError as exc:
            known = ", ".join(repr(m.value) for m in Linearization)
            raise EkfSlamError(
                f"linearization must be one of {known}, got {self.linearization!r}"
            ) from exc
        iterations = self.update_iterations
        if isinstance(iterations, bool) or not isinstance(iterations, (int, np.integer)) or (
            iterations < 1
        ):
            raise EkfSlamError(f"update_iterations must be an integer >= 1, got {iterations!r}")
        set_field(self, "update_iterations", int(iterations))
        if iterations > 1 and self.linearization is not Linearization.CURRENT:
            raise EkfSlamError(
                "update_iterations > 1 (the iterated EKF) needs linearization 'current', got "
                f"{self.linearization.value!r} (first estimates fix H)"
            )
        set_field(
            self,
            "initial_pose_cov_diag",
            positive_diag("initial_pose_cov_diag", self.initial_pose_cov_diag, POSE_DIM),
        )
        if not isinstance(self.initial_pose, (tuple, list)) or len(self.initial_pose) != POSE_DIM:
            raise EkfSlamError(
                f"initial_pose must be a tuple (x m, y m, psi rad), got {self.initial_pose!r}"
            )
        x0, y0, psi0 = (
            finite_float(f"initial_pose[{i}]", v) for i, v in enumerate(self.initial_pose)
        )
        set_field(self, "initial_pose", (x0, y0, wrap_angle_slam(psi0)))
        gates = check_gates(self.association_gate, self.new_landmark_gate)
        set_field(self, "association_gate", gates[0])
        set_field(self, "new_landmark_gate", gates[1])
        managed = check_map_management(
            max_landmarks=self.max_landmarks,
            confirm_sightings=self.confirm_sightings,
            tentative_timeout_scans=self.tentative_timeout_scans,
            merge_gate=self.merge_gate,
        )
        for name, value in managed.items():
            set_field(self, name, value)


@dataclass(frozen=True, kw_only=True)
class UpdateReport:
    """Outcome of one :meth:`EkfSlam.update` call."""

    associations: tuple[int | None, ...]  # landmark index per observation (None = discarded)
    new_landmarks: tuple[int, ...]  # indices created in this update
    nis: tuple[float, ...]  # NIS of each associated (not new) observation, in observation order
    # observations discarded as ambiguous: min d^2 between the gates, their landmark taken by a
    # nearer observation, a second sighting of a landmark created in this scan, or range ~ 0
    rejected: int
    discarded_map_full: int = 0  # would-be new landmarks dropped because max_landmarks is reached
    # Map management after the update (indices above are those before it): pairs (kept, removed)
    # fused as one landmark, in order, each pair in the indices of that moment; then the
    # tentative landmarks removed for want of sightings (indices after the merges).
    merged: tuple[tuple[int, int], ...] = ()
    pruned: tuple[int, ...] = ()


class EkfSlam:
    """EKF-SLAM over pose + static point landmarks (eqs. 37-43), O(n^2) per observation."""

    def __init__(self, *, config: EkfSlamConfig) -> None:
        if not isinstance(config, EkfSlamConfig):
            raise EkfSlamError(f"config must be an EkfSlamConfig, got {type(config).__name__}")
        self._config = config
        self._x: FloatArray = np.array(config.initial_pose, dtype=np.float64)
        self._P: FloatArray = np.diag(np.array(config.initial_pose_cov_diag, dtype=np.float64))
        self._r_obs: FloatArray = np.diag(
            np.array(config.observation_noise_cov_diag, dtype=np.float64)
        )
        self._r_range_m2, self._r_bearing_rad2 = config.observation_noise_cov_diag
        self._midpoint = config.motion_discretization is MotionDiscretization.MIDPOINT
        # FIRST_ESTIMATES (FEJ): the Jacobians' linearisation points -- each landmark's position
        # at its initialisation, and the position predicted for this step (p_k|k-1)
        self._fej = config.linearization is Linearization.FIRST_ESTIMATES
        self._first_landmarks: list[tuple[float, float]] = []
        self._iterations = config.update_iterations
        self._predicted_xy: tuple[float, float] | None = None
        self._book = LandmarkBook(
            confirm_sightings=config.confirm_sightings,
            tentative_timeout_scans=config.tentative_timeout_scans,
        )

    # ------------------------------------------------------------------ accessors

    @property
    def config(self) -> EkfSlamConfig:
        """Return the filter's configuration."""
        return self._config

    @property
    def num_landmarks(self) -> int:
        """Return the number of landmarks in the state."""
        return int(self._x.shape[0] - POSE_DIM) // LANDMARK_DIM

    @property
    def pose(self) -> FloatArray:
        """(3,) copy: x m, y m, psi rad (map frame)."""
        return self._x[:POSE_DIM].copy()

    @property
    def pose_cov(self) -> FloatArray:
        """(3, 3) copy of the pose covariance."""
        return self._P[:POSE_DIM, :POSE_DIM].copy()

    @property
    def landmarks(self) -> FloatArray:
        """(m, 2) copy of the *confirmed* landmark positions (m, map frame), in index order.

        This is the published map.  Tentative landmarks are in :attr:`state_landmarks` only.
        """
        return self.state_landmarks[self.confirmed]

    @property
    def landmark_covs(self) -> FloatArray:
        """(m, 2, 2) marginal covariance of each confirmed landmark (m^2), as :attr:`landmarks`."""
        return self.state_landmark_covs[self.confirmed]

    @property
    def confirmed(self) -> NDArray[np.bool_]:
        """(n,) mask over the internal indices: landmark sighted >= confirm_sightings times."""
        return self._book.confirmed()

    @property
    def sightings(self) -> tuple[int, ...]:
        """Sightings (associated observations, creation included) per internal index."""
        return tuple(self._book.sightings)

    @property
    def state_landmarks(self) -> FloatArray:
        """(n, 2) copy of every landmark in the state (tentative too), row = internal index."""
        return self._x[POSE_DIM:].reshape(-1, LANDMARK_DIM).copy()

    @property
    def state_landmark_covs(self) -> FloatArray:
        """(n, 2, 2) marginal covariance of every landmark in the state (m^2)."""
        index = np.arange(self.num_landmarks)[:, None]
        rows = POSE_DIM + LANDMARK_DIM * index + np.arange(LANDMARK_DIM)
        covs: FloatArray = self._P[rows[:, :, None], rows[:, None, :]]
        return covs

    @property
    def state(self) -> FloatArray:
        """(3 + 2n,) copy of the full state."""
        return self._x.copy()

    @property
    def covariance(self) -> FloatArray:
        """(3 + 2n, 3 + 2n) copy of the full covariance."""
        return self._P.copy()

    @property
    def external_id_map(self) -> dict[int, int]:
        """Copy of the external landmark id -> internal index map (known correspondences)."""
        return dict(self._book.index_of_id)

    def pose_nees(self, true_pose: Sequence[float]) -> float:
        """Pose NEES ``e^T P_rr^-1 e`` with ``e = true - estimate`` (heading error wrapped)."""
        error = finite_vector("true_pose", true_pose, POSE_DIM) - self._x[:POSE_DIM]
        error[2] = wrap_angle_slam(float(error[2]))
        return float(error @ np.linalg.solve(self._P[:POSE_DIM, :POSE_DIM], error))

    # ------------------------------------------------------------------ prediction

    def predict(
        self,
        *,
        speed_mps: float,
        yaw_rate_radps: float,
        dt_s: float,
        end_speed_mps: float | None = None,
        end_yaw_rate_radps: float | None = None,
    ) -> None:
        """Eqs. 37-38 and 43: propagate the pose over one interval; landmarks static. O(n).

        ``speed_mps``/``yaw_rate_radps``: odometry at the start of the interval.  With
        ``MotionDiscretization.EULER`` (eq. 38 as printed) only they are used.  With ``MIDPOINT``
        (ours) the model uses the interval means of the start and end odometry
        (``end_*``, the odometry at the end of the interval; omitted = held constant) and
        the mid-interval heading.  Q_k: see :meth:`process_noise`.
        """
        speed, yaw_rate = self._interval_input(
            speed_mps, yaw_rate_radps, end_speed_mps, end_yaw_rate_radps
        )
        step_m, turn_rad = motion_increments(speed, yaw_rate, dt_s)
        x, P = self._x, self._P
        psi = float(x[2])
        q = self._process_noise(psi, speed, yaw_rate, float(dt_s))
        h = travel_heading(psi, turn_rad, self._midpoint)
        cos_h, sin_h = math.cos(h), math.sin(h)
        # F = I + f02 e0 e2^T + f12 e1 e2^T (motion_jacobian).  F P: two row operations on the
        # pose rows; (F P) F^T: two column operations on the pose columns.  Landmark-landmark
        # blocks are untouched, so this is O(n); P_rm <- F P_rm comes out of the row operations.
        f02, f12 = -step_m * sin_h, step_m * cos_h
        if self._fej:
            # FEJ: F's position column is J (p_k+1|k - p_k|k-1), the step from the previous
            # *prediction* (not from the updated p_k|k): Huang, Mourikis, Roumeliotis (2010)
            start_x, start_y = self._predicted_xy or (float(x[0]), float(x[1]))
            f02 = -(float(x[1]) + step_m * sin_h - start_y)
            f12 = float(x[0]) + step_m * cos_h - start_x
        x[0] += step_m * cos_h
        x[1] += step_m * sin_h
        x[2] = wrap_angle_slam(psi + turn_rad)
        if self._fej:
            self._predicted_xy = (float(x[0]), float(x[1]))
        P[0] += f02 * P[2]
        P[1] += f12 * P[2]
        P[:, 0] += f02 * P[:, 2]
        P[:, 1] += f12 * P[:, 2]
        P[0, 0] += q[0, 0]
        P[1, 1] += q[1, 1]
        P[2, 2] += q[2, 2]
        if self._midpoint:  # the heading noise moves the travel direction: position-heading terms
            P[0, 2] += q[0, 2]
            P[2, 0] += q[0, 2]
            P[1, 2] += q[1, 2]
            P[2, 1] += q[1, 2]
        p01 = 0.5 * (float(P[0, 1]) + float(P[1, 0])) + q[0, 1]  # the only entry not bitwise
        P[0, 1] = p01  # symmetric after the row/column operations
        P[1, 0] = p01

    def process_noise(
        self,
        *,
        speed_mps: float,
        yaw_rate_radps: float,
        dt_s: float,
        end_speed_mps: float | None = None,
        end_yaw_rate_radps: float | None = None,
    ) -> FloatArray:
        """Return the Q_k (3, 3) that :meth:`predict` with these arguments would add now.

        ``ProcessNoiseModel.TABLE3``: Table III's fixed diag.  ``ODOMETRY`` (ours):
        :func:`odometry_process_noise` at the current heading with the interval's input.
        """
        speed, yaw_rate = self._interval_input(
            speed_mps, yaw_rate_radps, end_speed_mps, end_yaw_rate_radps
        )
        motion_increments(speed, yaw_rate, dt_s)
        return self._process_noise(float(self._x[2]), speed, yaw_rate, float(dt_s))

    def _interval_input(
        self, speed: float, yaw_rate: float, end_speed: float | None, end_yaw_rate: float | None
    ) -> tuple[float, float]:
        """Validate and return the (V, omega) the motion model applies over the interval."""
        speed = finite_float("speed_mps", speed)
        yaw_rate = finite_float("yaw_rate_radps", yaw_rate)
        if (end_speed is None) != (end_yaw_rate is None):
            raise EkfSlamError("end_speed_mps and end_yaw_rate_radps must be given together")
        if end_speed is None or end_yaw_rate is None:
            return speed, yaw_rate
        end_speed = finite_float("end_speed_mps", end_speed)
        end_yaw_rate = finite_float("end_yaw_rate_radps", end_yaw_rate)
        if not self._midpoint:
            return speed, yaw_rate
        return 0.5 * (speed + end_speed), 0.5 * (yaw_rate + end_yaw_rate)

    def _process_noise(
        self, psi_rad: float, speed: float, yaw_rate: float, dt_s: float
    ) -> FloatArray:
        config = self._config
        if config.process_noise_model is ProcessNoiseModel.TABLE3:
            return np.diag(np.array(config.system_noise_cov_diag))
        return odometry_process_noise(
            (0.0, 0.0, psi_rad),
            speed_mps=speed,
            yaw_rate_radps=yaw_rate,
            dt_s=dt_s,
            odometry_noise_std=config.odometry_noise_std,
            model_error_std=config.model_error_std,
            midpoint=self._midpoint,
        )

    # ------------------------------------------------------------------ update

    def update(
        self, observations: Sequence[RangeBearing], *, landmark_ids: Sequence[int] | None = None
    ) -> UpdateReport:
        """Eqs. 39-40: sequential EKF update with data association, then landmark initialisation.

        ``landmark_ids=None``: unknown correspondences (Mahalanobis gates, greedy
        nearest-first, one observation per landmark per scan).  Otherwise one
        external id per observation: a known id updates its landmark, a new id
        creates one.  Validation happens before any state change.
        """
        z = validate_observations(observations)
        ids = None if landmark_ids is None else validate_ids(landmark_ids, len(z))
        num_obs = len(z)
        self._book.scan += 1
        if num_obs == 0:
            pruned = self._prune_tentative()
            return UpdateReport(
                associations=(), new_landmarks=(), nis=(), rejected=0, pruned=pruned
            )

        if ids is None:
            matches, new_candidates, rejected = associate(
                self._x,
                self._P,
                z,
                r_range_m2=self._r_range_m2,
                r_bearing_rad2=self._r_bearing_rad2,
                association_gate=self._config.association_gate,
                new_landmark_gate=self._config.new_landmark_gate,
            )
        else:
            matches, new_candidates = {}, []
            for i, ext_id in enumerate(ids):
                if ext_id in self._book.index_of_id:
                    matches[i] = self._book.index_of_id[ext_id]
                else:
                    new_candidates.append(i)
            rejected = 0

        associations: list[int | None] = [None] * num_obs
        nis_values: list[float] = []
        for i in sorted(matches):
            value = self._update_one(float(z[i, 0]), float(z[i, 1]), matches[i])
            if value is None:  # landmark on top of the pose: unobservable, discard
                rejected += 1
                continue
            associations[i] = matches[i]
            nis_values.append(value)
            self._book.sighted(matches[i])

        new_landmarks: list[int] = []
        map_full = 0
        for i in new_candidates:
            z_r, z_b = float(z[i, 0]), float(z[i, 1])
            if ids is None and any(
                (d2 := self._mahalanobis_sq(z_r, z_b, j)) is not None
                and d2 <= self._config.new_landmark_gate
                for j in new_landmarks
            ):
                rejected += 1  # second sighting of a landmark created in this very scan
                continue
            if self.num_landmarks >= self._config.max_landmarks:
                map_full += 1
                continue
            index = self._add_landmark(z_r, z_b)
            if ids is not None:  # a known identity: no doubt to confirm
                self._book.identified(index, ids[i])
            associations[i] = index
            new_landmarks.append(index)

        if matches:
            self._P = 0.5 * (self._P + self._P.T)
        touched = [j for j in associations if j is not None]
        merged = self._merge_duplicates(touched) if ids is None else ()
        pruned = self._prune_tentative()
        return UpdateReport(
            associations=tuple(associations),
            new_landmarks=tuple(new_landmarks),
            nis=tuple(nis_values),
            rejected=rejected,
            discarded_map_full=map_full,
            merged=merged,
            pruned=pruned,
        )

    # ------------------------------------------------------------------ map management

    def merge_distances_sq(self, j: int) -> FloatArray:
        """Return the (n,) Mahalanobis d^2 of ``l_i - l_j`` for every landmark i (inf at i = j).

        ``S_ij = P_ii + P_jj - P_ij - P_ji`` is the joint covariance of the difference, so the
        shared pose error cancels; d^2 ~ chi2(2) if i and j are one landmark. O(n).
        """
        return np.array(merge_distances(self._x, self._P, j))

    def _merge_duplicates(self, touched: Sequence[int]) -> tuple[tuple[int, int], ...]:
        """Fuse every landmark updated or created this scan with one that is statistically it."""
        gate = self._config.merge_gate
        if gate <= 0.0:
            return ()
        candidates = set(touched)
        done: list[tuple[int, int]] = []
        while candidates:
            pair = closest_pair(self._x, self._P, candidates, gate)
            if pair is None:
                break
            keep, drop = pair
            self._fuse(keep, drop)
            done.append((keep, drop))
            candidates = {c - (c > drop) for c in candidates if c != drop} | {keep}
        return tuple(done)

    def _fuse(self, keep: int, drop: int) -> None:
        """Fuse landmark ``drop`` into ``keep`` (``landmark_map.fuse``), counts included."""
        self._x, self._P = fuse(self._x, self._P, keep, drop)
        self._book.fused(keep, drop)
        del self._first_landmarks[drop]

    def _prune_tentative(self) -> tuple[int, ...]:
        """Remove tentative landmarks not sighted for more than tentative_timeout_scans."""
        stale = self._book.stale()
        for j in reversed(stale):
            self._remove_landmark(j)
        return tuple(stale)

    def _remove_landmark(self, j: int) -> None:
        """Marginalise landmark j out of the state (drop its rows and columns); re-index."""
        self._x, self._P = remove(self._x, self._P, j)
        self._book.removed(j)
        del self._first_landmarks[j]

    # ------------------------------------------------------------------ internals

    def _linearize_at(self, j: int) -> tuple[float, float, float, float] | None:
        """FEJ: H's point for landmark j (predicted position, first estimate); else None."""
        if not self._fej:
            return None
        ox, oy = self._predicted_xy or (float(self._x[0]), float(self._x[1]))
        return (ox, oy, *self._first_landmarks[j])

    def _mahalanobis_sq(self, z_r: float, z_b: float, j: int) -> float | None:
        return mahalanobis_sq(
            self._x, self._P, z_r, z_b, j, r_range_m2=self._r_range_m2,
            r_bearing_rad2=self._r_bearing_rad2, linearize_at=self._linearize_at(j),
        )

    def _update_one(self, z_r: float, z_b: float, j: int) -> float | None:
        """Make one sequential EKF (or IEKF) update with landmark j; return its NIS. O(n^2)."""
        if self._iterations > 1:
            return iterated_update(
                self._x, self._P, z_r, z_b, j, r_range_m2=self._r_range_m2,
                r_bearing_rad2=self._r_bearing_rad2, iterations=self._iterations,
            )
        terms = sparse_innovation(
            self._x, self._P, z_r, z_b, j, r_range_m2=self._r_range_m2,
            r_bearing_rad2=self._r_bearing_rad2, linearize_at=self._linearize_at(j),
        )
        if terms is None:
            return None
        nu, hp, s_inv = terms
        apply_correction(self._x, self._P, nu, hp, s_inv)
        return nis(nu, s_inv)

    def _add_landmark(self, z_r: float, z_b: float) -> int:
        """Append landmark g(pose, z) with its full cross-covariance; return its index."""
        self._x, self._P = augment(self._x, self._P, self._r_obs, z_r, z_b)
        self._first_landmarks.append((float(self._x[-2]), float(self._x[-1])))
        self._book.added()
        return self.num_landmarks - 1
