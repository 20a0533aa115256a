"""EKF-SLAM core (paper section III-C, eqs. 37-43): pure numpy, no ROS.

State and frames
----------------
Full state ``x = [x, y, psi, x_1, y_1, ..., x_n, y_n]`` in the map frame
(metres, metres, radians, then landmark positions in metres); the covariance
``P`` is ``(3+2n, 3+2n)``.  Heading and bearings are wrapped to (-pi, pi].

* Prediction, eqs. 37-38 and 43: the pose follows the track-odometry motion
  model ``f`` (eq. 38) plus white noise of covariance ``Q_k``; landmarks are
  static (eq. 43).  Only the pose rows/columns of ``P`` change:
  ``P_rr <- F P_rr F^T + Q_k`` and ``P_rm <- F P_rm``, which is O(n).
* Discretisation of eq. 38 over [t_k-1, t_k] (``motion_discretization``):
  ``euler`` (paper, as printed) applies the odometry sampled at t_k-1 along the
  heading at t_k-1; ``midpoint`` (ours, default) applies the mean of the
  odometry at t_k-1 and t_k along the mid-interval heading ``psi + T omega / 2``.
  The printed form lags the truth by half a step: measured on the simulator
  (paper scenario and random worlds, true V and omega fed to the model), its
  per-step error was 1.3-2.1 mrad RMS in heading (up to 43 mrad when the yaw rate
  jumps, e.g. at a reversal) against the odometry's own sigma_omega T = 0.45 mrad,
  and 0.1 mm along / 0.03 mm across the track.  The midpoint form cuts these to
  0.001 mrad, 0.01 mm and 0.002 mm, far below the odometry noise.
* Process noise ``Q_k`` (``process_noise_model``):
  ``table3`` (paper): Table III's fixed ``Q_sys`` once per step, 1 cm / 1 deg,
  i.e. 40-55x the odometry's real error per step.
  ``odometry`` (ours, default), as in Probabilistic Robotics (ch. 5, 7) and
  robot_localization: ``Q_k = G_u diag(sigma_V^2, sigma_omega^2) G_u^T + Q_floor``
  with ``G_u = d f / d (V, omega)`` (:func:`motion_input_jacobian`; the sampling
  period T enters it) and the filter's model of the odometry noise
  (``odometry_noise_std``; default = the simulator's).  With the midpoint form
  the same odometry sample enters two successive intervals with weight 1/2; Q_k
  treats the noise as white with the same long-run variance.
  ``Q_floor`` (``model_error_std``, ours) is white in continuous time (times T),
  along-track / cross-track / heading in the body frame.  The simulator's
  odometry (``rover_sim.dynamics.measure_odometry``) measures the *body* speed and
  yaw rate (plus white noise), not the track speed, so track slip in rough
  terrain does not bias it; what remains is the discretisation error above.  The
  default (1e-4 m, 3e-5 m, 3e-5 rad per sqrt(s), i.e. 0.03 mm, 0.01 mm, 0.01 mrad
  per 0.09 s step) is about 3x that error, and keeps ``P`` positive definite
  across the track (the odometry alone gives no cross-track noise).  An odometry
  that measures track speed would need a floor of the order of the slip ratio
  times V (5-25 % of it here): raise ``model_error_std[0]`` accordingly.
* Update, eqs. 39-40: range and bearing of landmark j seen from the pose,
  with observation noise ``R_obs`` (``observation_noise_cov_diag``:
  range m^2, bearing rad^2; the paper's eq. 41 swaps the letters Q/R, the
  names here cannot be confused).  Observations are applied one at a time
  (sequential EKF).  ``H`` is non-zero only in the 3 pose columns and the
  2 columns of landmark j, so ``H P`` is a (2, dim) product with inner
  dimension 5 (O(n)) and ``P -= K S K^T = (H P)^T S^-1 (H P)`` is a single
  rank-2 update (O(n^2)).  No (dim, dim) Jacobian is ever built.
* New landmarks: ``l = g(pose, z)`` (inverse of eqs. 39-40) with the full
  cross-covariance ``P_ll = Gx P_rr Gx^T + Gz R_obs Gz^T`` and
  ``P_l,all = Gx P_r,all`` (Gx, Gz the Jacobians of ``g``).
* Data association (the paper does not say how observations are matched):
  known correspondences via external ids, or unknown correspondences via
  Mahalanobis gating, greedy nearest-first, at most one observation per
  landmark per scan.  ``d^2 <= association_gate`` -> match;
  no match and min ``d^2 > new_landmark_gate`` -> new landmark; otherwise the
  observation is ambiguous and discarded.  For a consistent filter an
  observation of a mapped landmark exceeds a gate g with probability exp(-g/2):
  with ~10^4 observations per run, 13.82 (chi2 99.9 %) spawns ~10 duplicates per
  run; the default 40 (~1 - 2e-9) none, while a landmark not yet mapped is
  typically at d^2 ~ 10^3-10^4 from every mapped one.
* Map management (ours): a new landmark is *tentative* until it has been
  sighted ``confirm_sightings`` times (creation included); :attr:`EkfSlam.landmarks`
  (the published map) holds only confirmed ones, :attr:`EkfSlam.state_landmarks`
  all.  A tentative landmark unseen for more than ``tentative_timeout_scans``
  update calls is marginalised out (rows/columns dropped).  After each update
  every landmark that was sighted or created is tested against all others:
  ``d^2 = (l_i - l_j)^T (P_ii + P_jj - P_ij - P_ji)^-1 (l_i - l_j) <= merge_gate``
  means the two are one landmark; they are fused by the noise-free constraint
  update ``l_i - l_j = 0`` (an O(n^2) rank-2 update) and the newer is
  marginalised out.  Landmarks with external ids are confirmed at once and never
  merged or pruned.  Indices in an :class:`UpdateReport` are those before the
  merges/removals it reports.

Use of filterpy
---------------
filterpy (``filterpy.kalman.ExtendedKalmanFilter``) is the *reference*
implementation: the test suite checks that this module's sparse prediction and
sparse update give the same ``x`` and ``P`` as filterpy's dense
``ExtendedKalmanFilter.predict`` / ``.update`` on the same problem.  The
runtime path does not import filterpy because its EKF is dense by design:
``predict`` forms ``F P F^T`` with a full (dim, dim) ``F`` and ``update``
forms the Joseph product ``(I - K H) P (I - K H)^T`` with a full (2, dim)
``H`` -- both O(n^3) per step -- it has a fixed ``dim_x`` (no state
augmentation for new landmarks), and its linear ``predict_x`` does not apply
eq. 38.  Holding ``x``/``P`` in a filterpy instance while bypassing all of its
methods would add nothing, so the O(n^2) update is written here and verified
against filterpy instead.

Errors
------
Every bad input (NaN/inf, non-positive variances, wrong shapes or types,
``dt_s <= 0``) raises :class:`EkfSlamError` with a message naming the
offending value; :meth:`EkfSlam.predict` and :meth:`EkfSlam.update` validate
everything before they touch the state, so a rejected call leaves the filter
exactly as it was.  The one error raised mid-update is a non-positive-definite
innovation covariance (a diverged filter, not bad input); the state is then
not restored.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

FloatArray = NDArray[np.float64]

POSE_DIM: Final[int] = 3
LANDMARK_DIM: Final[int] = 2
OBS_DIM: Final[int] = 2
_TWO_PI: Final[float] = 2.0 * math.pi
# Below this predicted range (m) eqs. 39-40 are singular; such a pair is never matched.
_MIN_PREDICTED_RANGE_M: Final[float] = 1e-6


class EkfSlamError(ValueError):
    """Bad input to the EKF-SLAM core (configuration, controls or observations)."""


class ProcessNoiseModel(str, Enum):
    """How the per-step pose noise Q_k of the prediction (eq. 37) is formed."""

    ODOMETRY = "odometry"  # ours (default): G_u diag(sigma_V^2, sigma_omega^2) G_u^T + floor dt
    TABLE3 = "table3"  # paper: fixed Q_sys = Table III's diag, added once per step


class MotionDiscretization(str, Enum):
    """How eq. 38 integrates the odometry over one sampling interval [t_k-1, t_k]."""

    MIDPOINT = "midpoint"  # ours (default): mean of the odometry at t_k-1 and t_k, mid heading
    EULER = "euler"  # paper, eq. 38 as printed: odometry at t_k-1, heading at t_k-1


# --------------------------------------------------------------------------- helpers


def wrap_angle(angle_rad: float) -> float:
    """Wrap an angle (rad) to (-pi, pi]."""
    wrapped = math.pi - (math.pi - angle_rad) % _TWO_PI
    if wrapped <= -math.pi:  # (pi - a) % 2pi may round up to exactly 2pi
        wrapped += _TWO_PI
    return wrapped


def _wrap_angles(angles_rad: FloatArray) -> FloatArray:
    """Vectorised :func:`wrap_angle`: element-wise to (-pi, pi]."""
    wrapped = math.pi - np.mod(math.pi - angles_rad, _TWO_PI)
    return np.where(wrapped <= -math.pi, wrapped + _TWO_PI, wrapped)


def _finite_float(name: str, value: object) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise EkfSlamError(f"{name} must be a real number, got {type(value).__name__} {value!r}")
    result = float(value)
    if not math.isfinite(result):
        raise EkfSlamError(f"{name} must be finite, got {result!r}")
    return result


def _finite_vector(name: str, value: ArrayLike, size: int) -> FloatArray:
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise EkfSlamError(f"{name} must be a numeric vector of length {size}: {exc}") from exc
    if array.shape != (size,):
        raise EkfSlamError(f"{name} must have shape ({size},), got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise EkfSlamError(f"{name} must be finite, got {array.tolist()}")
    return array


def _positive_diag(name: str, value: object, size: int) -> tuple[float, ...]:
    if not isinstance(value, (tuple, list)) or len(value) != size:
        raise EkfSlamError(f"{name} must be a tuple of {size} variances, got {value!r}")
    entries = tuple(_finite_float(f"{name}[{i}]", v) for i, v in enumerate(value))
    for i, variance in enumerate(entries):
        if variance <= 0.0:
            raise EkfSlamError(f"{name}[{i}] must be a positive variance, got {variance!r}")
    return entries


def _nonnegative_stds(name: str, value: object, size: int) -> tuple[float, ...]:
    if not isinstance(value, (tuple, list)) or len(value) != size:
        raise EkfSlamError(f"{name} must be a tuple of {size} standard deviations, got {value!r}")
    entries = tuple(_finite_float(f"{name}[{i}]", v) for i, v in enumerate(value))
    for i, std in enumerate(entries):
        if std < 0.0:
            raise EkfSlamError(f"{name}[{i}] must be a standard deviation >= 0, got {std!r}")
    return entries


def _inv_sym2(s00: float, s01: float, s11: float) -> tuple[float, float, float]:
    """Inverse of the symmetric 2x2 innovation covariance [[s00, s01], [s01, s11]]."""
    det = s00 * s11 - s01 * s01
    if not (det > 0.0 and s00 > 0.0 and math.isfinite(det)):
        raise EkfSlamError(
            f"innovation covariance is not positive definite (det={det!r}); the filter diverged"
        )
    return s11 / det, -s01 / det, s00 / det


# --------------------------------------------------------------------------- value types


@dataclass(frozen=True, kw_only=True)
class RangeBearing:
    """One observation in the sensor frame (= base_link), eq. 39.

    ``range_m`` > 0 in metres, ``bearing_rad`` in radians (wrapped on use).
    """

    range_m: float
    bearing_rad: float

    def __post_init__(self) -> None:
        range_m = _finite_float("RangeBearing.range_m", self.range_m)
        bearing_rad = _finite_float("RangeBearing.bearing_rad", self.bearing_rad)
        if range_m <= 0.0:
            raise EkfSlamError(f"RangeBearing.range_m must be > 0 m, got {range_m!r}")
        object.__setattr__(self, "range_m", range_m)
        object.__setattr__(self, "bearing_rad", bearing_rad)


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
    # TABLE3 profile: per-step pose noise Q_sys diag (m^2, m^2, rad^2), paper Table III.
    system_noise_cov_diag: tuple[float, float, float]
    # ODOMETRY profile (ours): the filter's model of the odometry noise, sigma_V (m/s) and
    # sigma_omega (rad/s); by default equal to the simulator's odom_*_std.
    odometry_noise_std: tuple[float, float]
    # ODOMETRY profile (ours): model-error floor, white in continuous time, in the body frame:
    # along-track m/sqrt(s), cross-track m/sqrt(s), heading rad/sqrt(s); Q_floor = diag^2 * dt
    # rotated into the map frame.  Sized from the measured error of eq. 38 (see the module doc).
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
        try:
            set_field(self, "process_noise_model", ProcessNoiseModel(self.process_noise_model))
        except ValueError as exc:
            known = ", ".join(repr(m.value) for m in ProcessNoiseModel)
            raise EkfSlamError(
                f"process_noise_model must be one of {known}, got {self.process_noise_model!r}"
            ) from exc
        try:
            set_field(
                self, "motion_discretization", MotionDiscretization(self.motion_discretization)
            )
        except ValueError as exc:
            known = ", ".join(repr(m.value) for m in MotionDiscretization)
            raise EkfSlamError(
                f"motion_discretization must be one of {known}, got {self.motion_discretization!r}"
            ) from exc
        set_field(
            self,
            "odometry_noise_std",
            _nonnegative_stds("odometry_noise_std", self.odometry_noise_std, 2),
        )
        set_field(
            self, "model_error_std", _nonnegative_stds("model_error_std", self.model_error_std, 3)
        )
        set_field(
            self,
            "system_noise_cov_diag",
            _positive_diag("system_noise_cov_diag", self.system_noise_cov_diag, POSE_DIM),
        )
        set_field(
            self,
            "observation_noise_cov_diag",
            _positive_diag("observation_noise_cov_diag", self.observation_noise_cov_diag, OBS_DIM),
        )
        set_field(
            self,
            "initial_pose_cov_diag",
            _positive_diag("initial_pose_cov_diag", self.initial_pose_cov_diag, POSE_DIM),
        )
        if not isinstance(self.initial_pose, (tuple, list)) or len(self.initial_pose) != POSE_DIM:
            raise EkfSlamError(
                f"initial_pose must be a tuple (x m, y m, psi rad), got {self.initial_pose!r}"
            )
        x0, y0, psi0 = (
            _finite_float(f"initial_pose[{i}]", v) for i, v in enumerate(self.initial_pose)
        )
        set_field(self, "initial_pose", (x0, y0, wrap_angle(psi0)))
        association_gate = _finite_float("association_gate", self.association_gate)
        new_landmark_gate = _finite_float("new_landmark_gate", self.new_landmark_gate)
        if association_gate <= 0.0:
            raise EkfSlamError(f"association_gate must be > 0, got {association_gate!r}")
        if new_landmark_gate < association_gate:
            raise EkfSlamError(
                f"new_landmark_gate ({new_landmark_gate!r}) must be >= association_gate "
                f"({association_gate!r})"
            )
        set_field(self, "association_gate", association_gate)
        set_field(self, "new_landmark_gate", new_landmark_gate)
        if (
            isinstance(self.max_landmarks, bool)
            or not isinstance(self.max_landmarks, (int, np.integer))
            or self.max_landmarks < 1
        ):
            raise EkfSlamError(
                f"max_landmarks must be a positive integer, got {self.max_landmarks!r}"
            )
        set_field(self, "max_landmarks", int(self.max_landmarks))
        for name, minimum in (("confirm_sightings", 1), ("tentative_timeout_scans", 1)):
            value = getattr(self, name)
            if (
                isinstance(value, bool)
                or not isinstance(value, (int, np.integer))
                or value < minimum
            ):
                raise EkfSlamError(f"{name} must be an integer >= {minimum}, got {value!r}")
            set_field(self, name, int(value))
        merge_gate = _finite_float("merge_gate", self.merge_gate)
        if merge_gate < 0.0:
            raise EkfSlamError(f"merge_gate must be >= 0 (0 = never merge), got {merge_gate!r}")
        set_field(self, "merge_gate", merge_gate)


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


# --------------------------------------------------------------------------- models


def _motion_increments(
    speed_mps: float, yaw_rate_radps: float, dt_s: float
) -> tuple[float, float]:
    """Validate the inputs; return (T V in m, T omega in rad) of eq. 38."""
    speed = _finite_float("speed_mps", speed_mps)
    yaw_rate = _finite_float("yaw_rate_radps", yaw_rate_radps)
    dt = _finite_float("dt_s", dt_s)
    if dt <= 0.0:
        raise EkfSlamError(f"dt_s must be > 0 s, got {dt!r}")
    return dt * speed, dt * yaw_rate


def _travel_heading(psi_rad: float, turn_rad: float, midpoint: bool) -> float:
    """Heading along which the step is taken: psi (eq. 38) or psi + T omega / 2 (midpoint)."""
    return psi_rad + 0.5 * turn_rad if midpoint else psi_rad


def motion_model(
    pose: ArrayLike,
    *,
    speed_mps: float,
    yaw_rate_radps: float,
    dt_s: float,
    midpoint: bool = False,
) -> FloatArray:
    """Eq. 38: ``[x + T V cos h, y + T V sin h, psi + T omega]`` (psi wrapped).

    ``h = psi`` as printed (``midpoint=False``); ``h = psi + T omega / 2`` with the midpoint
    discretisation (ours, :class:`MotionDiscretization`).
    """
    x, y, psi = _finite_vector("pose", pose, POSE_DIM)
    step_m, turn_rad = _motion_increments(speed_mps, yaw_rate_radps, dt_s)
    h = _travel_heading(float(psi), turn_rad, midpoint)
    return np.array(
        [x + step_m * math.cos(h), y + step_m * math.sin(h), wrap_angle(psi + turn_rad)]
    )


def motion_jacobian(
    pose: ArrayLike,
    *,
    speed_mps: float,
    yaw_rate_radps: float,
    dt_s: float,
    midpoint: bool = False,
) -> FloatArray:
    """Jacobian F = d f / d X of :func:`motion_model`, (3, 3)."""
    psi = float(_finite_vector("pose", pose, POSE_DIM)[2])
    step_m, turn_rad = _motion_increments(speed_mps, yaw_rate_radps, dt_s)
    h = _travel_heading(psi, turn_rad, midpoint)
    return np.array(
        [[1.0, 0.0, -step_m * math.sin(h)], [0.0, 1.0, step_m * math.cos(h)], [0.0, 0.0, 1.0]]
    )


def motion_input_jacobian(
    pose: ArrayLike,
    *,
    speed_mps: float,
    yaw_rate_radps: float,
    dt_s: float,
    midpoint: bool = False,
) -> FloatArray:
    """Jacobian G_u = d f / d (V, omega) of :func:`motion_model`, (3, 2).

    Eq. 38 as printed: ``[[T cos psi, 0], [T sin psi, 0], [0, T]]``; midpoint: the first two
    rows gain ``-T^2 V sin h / 2`` and ``T^2 V cos h / 2`` in the omega column.
    """
    psi = float(_finite_vector("pose", pose, POSE_DIM)[2])
    step_m, turn_rad = _motion_increments(speed_mps, yaw_rate_radps, dt_s)
    dt = float(dt_s)
    h = _travel_heading(psi, turn_rad, midpoint)
    c, s = math.cos(h), math.sin(h)
    lever = 0.5 * dt * step_m if midpoint else 0.0  # d h / d omega = T / 2, times T V
    return np.array([[dt * c, -lever * s], [dt * s, lever * c], [0.0, dt]])


def odometry_process_noise(
    pose: ArrayLike,
    *,
    speed_mps: float,
    yaw_rate_radps: float,
    dt_s: float,
    odometry_noise_std: tuple[float, float],
    model_error_std: tuple[float, float, float],
    midpoint: bool = False,
) -> FloatArray:
    """Per-step pose noise Q_k (3, 3) of the ODOMETRY profile (ours).

    ``Q_k = G_u diag(sigma_V^2, sigma_omega^2) G_u^T + Q_floor``: the odometry's white noise
    pushed through the motion model (G_u of :func:`motion_input_jacobian`), plus the
    model-error floor ``Q_floor = blockdiag(Rot(h) diag(s_a^2, s_c^2) Rot(h)^T, s_psi^2) T``
    (``model_error_std = (s_a, s_c, s_psi)``: along-track, cross-track, heading, per sqrt(s);
    ``h`` the travel heading), white in continuous time as in robot_localization.
    """
    g_u = motion_input_jacobian(
        pose, speed_mps=speed_mps, yaw_rate_radps=yaw_rate_radps, dt_s=dt_s, midpoint=midpoint
    )
    sd_v, sd_w = odometry_noise_std
    sd_a, sd_c, sd_psi = model_error_std
    dt = float(dt_s)
    q = (g_u * np.array([sd_v * sd_v, sd_w * sd_w])) @ g_u.T
    # Rot(h) diag(a, c) Rot(h)^T with cos h = g_u[0, 0] / T, sin h = g_u[1, 0] / T
    c, s = g_u[0, 0] / dt, g_u[1, 0] / dt
    q_a, q_c = dt * sd_a * sd_a, dt * sd_c * sd_c
    q[0, 0] += q_a * c * c + q_c * s * s
    q[1, 1] += q_a * s * s + q_c * c * c
    q[0, 1] += (q_a - q_c) * c * s
    q[1, 0] = q[0, 1]
    q[2, 2] += dt * sd_psi * sd_psi
    result: FloatArray = q
    return result


def observation_model(pose: ArrayLike, landmark: ArrayLike) -> FloatArray:
    """Eqs. 39-40: ``[sqrt(dx^2 + dy^2), atan2(dy, dx) - psi]`` (bearing wrapped), noise-free."""
    x, y, psi = _finite_vector("pose", pose, POSE_DIM)
    lx, ly = _finite_vector("landmark", landmark, LANDMARK_DIM)
    dx, dy = lx - x, ly - y
    return np.array([math.hypot(dx, dy), wrap_angle(math.atan2(dy, dx) - psi)])


def observation_jacobian(pose: ArrayLike, landmark: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Jacobians of eqs. 39-40: (dh/dpose (2, 3), dh/dlandmark (2, 2)).

    All other columns of the full H are zero (the sparsity the update uses).
    """
    x, y, psi = _finite_vector("pose", pose, POSE_DIM)
    lx, ly = _finite_vector("landmark", landmark, LANDMARK_DIM)
    dx, dy = lx - x, ly - y
    q = dx * dx + dy * dy
    r = math.sqrt(q)
    if r < _MIN_PREDICTED_RANGE_M:
        raise EkfSlamError(f"landmark coincides with the pose (range {r!r} m): Jacobian undefined")
    h_landmark = np.array([[dx / r, dy / r], [-dy / q, dx / q]])
    h_pose = np.array([[-dx / r, -dy / r, 0.0], [dy / q, -dx / q, -1.0]])
    return h_pose, h_landmark


def inverse_observation(pose: ArrayLike, observation: ArrayLike) -> FloatArray:
    """Inverse of eqs. 39-40: landmark ``[x + r cos(psi + b), y + r sin(psi + b)]`` (m)."""
    x, y, psi = _finite_vector("pose", pose, POSE_DIM)
    r, b = _finite_vector("observation", observation, OBS_DIM)
    angle = psi + b
    return np.array([x + r * math.cos(angle), y + r * math.sin(angle)])


def inverse_observation_jacobians(
    pose: ArrayLike, observation: ArrayLike
) -> tuple[FloatArray, FloatArray]:
    """Jacobians of :func:`inverse_observation`: (Gx = dg/dpose (2, 3), Gz = dg/dz (2, 2))."""
    _, _, psi = _finite_vector("pose", pose, POSE_DIM)
    r, b = _finite_vector("observation", observation, OBS_DIM)
    c, s = math.cos(psi + b), math.sin(psi + b)
    g_pose = np.array([[1.0, 0.0, -r * s], [0.0, 1.0, r * c]])
    g_obs = np.array([[c, -r * s], [s, r * c]])
    return g_pose, g_obs


# --------------------------------------------------------------------------- filter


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
        self._index_of_id: dict[int, int] = {}
        self._midpoint = config.motion_discretization is MotionDiscretization.MIDPOINT
        self._scan = 0  # update() calls so far
        self._sightings: list[int] = []  # per landmark (internal index): sightings so far
        self._last_seen: list[int] = []  # per landmark: scan of the last sighting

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
        return np.array(self._sightings, dtype=np.int64) >= self._config.confirm_sightings

    @property
    def sightings(self) -> tuple[int, ...]:
        """Sightings (associated observations, creation included) per internal index."""
        return tuple(self._sightings)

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
        return dict(self._index_of_id)

    def pose_nees(self, true_pose: Sequence[float]) -> float:
        """Pose NEES ``e^T P_rr^-1 e`` with ``e = true - estimate`` (heading error wrapped)."""
        error = _finite_vector("true_pose", true_pose, POSE_DIM) - self._x[:POSE_DIM]
        error[2] = wrap_angle(float(error[2]))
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
        step_m, turn_rad = _motion_increments(speed, yaw_rate, dt_s)
        x, P = self._x, self._P
        psi = float(x[2])
        q = self._process_noise(psi, speed, yaw_rate, float(dt_s))
        h = _travel_heading(psi, turn_rad, self._midpoint)
        cos_h, sin_h = math.cos(h), math.sin(h)
        x[0] += step_m * cos_h
        x[1] += step_m * sin_h
        x[2] = wrap_angle(psi + turn_rad)
        # F = I + f02 e0 e2^T + f12 e1 e2^T (motion_jacobian).  F P: two row operations on the
        # pose rows; (F P) F^T: two column operations on the pose columns.  Landmark-landmark
        # blocks are untouched, so this is O(n); P_rm <- F P_rm comes out of the row operations.
        f02, f12 = -step_m * sin_h, step_m * cos_h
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
        _motion_increments(speed, yaw_rate, dt_s)
        return self._process_noise(float(self._x[2]), speed, yaw_rate, float(dt_s))

    def _interval_input(
        self, speed: float, yaw_rate: float, end_speed: float | None, end_yaw_rate: float | None
    ) -> tuple[float, float]:
        """Validate and return the (V, omega) the motion model applies over the interval."""
        speed = _finite_float("speed_mps", speed)
        yaw_rate = _finite_float("yaw_rate_radps", yaw_rate)
        if (end_speed is None) != (end_yaw_rate is None):
            raise EkfSlamError("end_speed_mps and end_yaw_rate_radps must be given together")
        if end_speed is None or end_yaw_rate is None:
            return speed, yaw_rate
        end_speed = _finite_float("end_speed_mps", end_speed)
        end_yaw_rate = _finite_float("end_yaw_rate_radps", end_yaw_rate)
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
        z = self._validate_observations(observations)
        ids = None if landmark_ids is None else self._validate_ids(landmark_ids, len(z))
        num_obs = len(z)
        self._scan += 1
        if num_obs == 0:
            pruned = self._prune_tentative()
            return UpdateReport(
                associations=(), new_landmarks=(), nis=(), rejected=0, pruned=pruned
            )

        if ids is None:
            matches, new_candidates, rejected = self._associate(z)
        else:
            matches, new_candidates = {}, []
            for i, ext_id in enumerate(ids):
                if ext_id in self._index_of_id:
                    matches[i] = self._index_of_id[ext_id]
                else:
                    new_candidates.append(i)
            rejected = 0

        associations: list[int | None] = [None] * num_obs
        nis: list[float] = []
        for i in sorted(matches):
            value = self._update_one(float(z[i, 0]), float(z[i, 1]), matches[i])
            if value is None:  # landmark on top of the pose: unobservable, discard
                rejected += 1
                continue
            associations[i] = matches[i]
            nis.append(value)
            self._sightings[matches[i]] += 1
            self._last_seen[matches[i]] = self._scan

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
                self._index_of_id[ids[i]] = index
                self._sightings[index] = max(1, self._config.confirm_sightings)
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
            nis=tuple(nis),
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
        return np.array(self._merge_distances(j))

    def _merge_distances(self, j: int) -> list[float]:
        """Compute :meth:`merge_distances_sq` as a list, in scalar arithmetic.

        The map is small (tens of landmarks), so Python floats beat numpy's per-call
        overhead; every operation is the one the vectorised form did, in the same order
        (IEEE-exact + - * /), so the result is the same to the last bit.
        """
        n = self.num_landmarks
        if not 0 <= j < n:
            raise EkfSlamError(f"landmark index {j!r} out of range 0..{n - 1}")
        x, P = self._x, self._P
        cj = POSE_DIM + LANDMARK_DIM * j
        lm = x[POSE_DIM:].tolist()
        diag = np.diagonal(P)[POSE_DIM:].tolist()
        upper = np.diagonal(P, 1)[POSE_DIM::2].tolist()
        cross = P[POSE_DIM:, cj : cj + LANDMARK_DIM].tolist()  # rows (x_i, y_i) of Cov(., l_j)
        (pj00, pj01), (_, pj11) = P[cj : cj + LANDMARK_DIM, cj : cj + LANDMARK_DIM].tolist()
        xj, yj = lm[2 * j], lm[2 * j + 1]
        inf = math.inf
        out = []
        for i in range(n):
            if i == j:
                out.append(inf)
                continue
            d0, d1 = lm[2 * i] - xj, lm[2 * i + 1] - yj
            (c00, c01), (c10, c11) = cross[2 * i], cross[2 * i + 1]
            s00 = diag[2 * i] + pj00 - 2.0 * c00
            s11 = diag[2 * i + 1] + pj11 - 2.0 * c11
            s01 = upper[i] + pj01 - c01 - c10
            det = s00 * s11 - s01 * s01
            out.append((d0 * d0 * s11 - 2.0 * d0 * d1 * s01 + d1 * d1 * s00) / det
                       if det > 0.0 else inf)
        return out

    def _merge_duplicates(self, touched: Sequence[int]) -> tuple[tuple[int, int], ...]:
        """Fuse every landmark updated or created this scan with one that is statistically it."""
        gate = self._config.merge_gate
        if gate <= 0.0:
            return ()
        candidates = set(touched)
        done: list[tuple[int, int]] = []
        while candidates:
            best: tuple[float, int, int] | None = None
            for j in sorted(candidates):
                d2 = self._merge_distances(j)
                i = min(range(len(d2)), key=d2.__getitem__)  # the first smallest, as argmin
                if d2[i] <= gate and (best is None or d2[i] < best[0]):
                    best = (d2[i], i, j)
            if best is None:
                break
            _, i, j = best
            keep, drop = min(i, j), max(i, j)
            self._fuse(keep, drop)
            done.append((keep, drop))
            candidates = {c - (c > drop) for c in candidates if c != drop} | {keep}
        return tuple(done)

    def _fuse(self, keep: int, drop: int) -> None:
        """Fuse landmark ``drop`` into ``keep``.

        Condition on l_keep = l_drop (a noise-free EKF update, H = [.. I .. -I ..]), then
        marginalise l_drop out of the state.  O(n^2): one rank-2 downdate.
        """
        ck, cd = POSE_DIM + LANDMARK_DIM * keep, POSE_DIM + LANDMARK_DIM * drop
        hp = self._P[ck : ck + LANDMARK_DIM, :] - self._P[cd : cd + LANDMARK_DIM, :]  # H P
        s = hp[:, ck : ck + LANDMARK_DIM] - hp[:, cd : cd + LANDMARK_DIM]  # H P H^T
        s_inv = _inv_sym2(float(s[0, 0]), 0.5 * float(s[0, 1] + s[1, 0]), float(s[1, 1]))
        nu = self._x[cd : cd + LANDMARK_DIM] - self._x[ck : ck + LANDMARK_DIM]  # 0 - H x
        self._apply_gain(nu, hp, s_inv)
        self._P = 0.5 * (self._P + self._P.T)
        self._sightings[keep] += self._sightings[drop]
        self._last_seen[keep] = max(self._last_seen[keep], self._last_seen[drop])
        self._remove_landmark(drop)

    def _prune_tentative(self) -> tuple[int, ...]:
        """Remove tentative landmarks not sighted for more than tentative_timeout_scans."""
        config = self._config
        with_id = set(self._index_of_id.values())
        stale = [
            j
            for j in range(self.num_landmarks)
            if self._sightings[j] < config.confirm_sightings
            and self._scan - self._last_seen[j] > config.tentative_timeout_scans
            and j not in with_id
        ]
        for j in reversed(stale):
            self._remove_landmark(j)
        return tuple(stale)

    def _remove_landmark(self, j: int) -> None:
        """Marginalise landmark j out of the state (drop its rows and columns); re-index."""
        col = POSE_DIM + LANDMARK_DIM * j
        keep = np.r_[0:col, col + LANDMARK_DIM : self._x.shape[0]]
        self._x = self._x[keep]
        self._P = self._P[np.ix_(keep, keep)]
        del self._sightings[j]
        del self._last_seen[j]
        self._index_of_id = {
            ext: idx - (idx > j) for ext, idx in self._index_of_id.items() if idx != j
        }

    # ------------------------------------------------------------------ internals

    @staticmethod
    def _validate_observations(observations: Sequence[RangeBearing]) -> FloatArray:
        if isinstance(observations, (str, bytes)) or not isinstance(observations, Sequence):
            raise EkfSlamError(
                "observations must be a sequence of RangeBearing, "
                f"got {type(observations).__name__}"
            )
        z = np.empty((len(observations), OBS_DIM))
        for i, obs in enumerate(observations):
            if not isinstance(obs, RangeBearing):
                raise EkfSlamError(
                    f"observations[{i}] must be a RangeBearing, got {type(obs).__name__}"
                )
            range_m, bearing_rad = obs.range_m, obs.bearing_rad
            # Fast path for the normal case; the slow path produces the error message.
            if not (
                type(range_m) is float and type(bearing_rad) is float
                and math.isfinite(range_m) and math.isfinite(bearing_rad) and range_m > 0.0
            ):
                range_m = _finite_float(f"observations[{i}].range_m", range_m)
                bearing_rad = _finite_float(f"observations[{i}].bearing_rad", bearing_rad)
                if range_m <= 0.0:
                    raise EkfSlamError(f"observations[{i}].range_m must be > 0 m, got {range_m!r}")
            z[i, 0] = range_m
            z[i, 1] = wrap_angle(bearing_rad)
        return z

    @staticmethod
    def _validate_ids(landmark_ids: Sequence[int], num_obs: int) -> list[int]:
        if isinstance(landmark_ids, (str, bytes)) or not isinstance(landmark_ids, Sequence):
            raise EkfSlamError(
                f"landmark_ids must be a sequence of int, got {type(landmark_ids).__name__}"
            )
        if len(landmark_ids) != num_obs:
            raise EkfSlamError(
                f"landmark_ids has {len(landmark_ids)} entries for {num_obs} observations"
            )
        ids: list[int] = []
        for i, ext_id in enumerate(landmark_ids):
            if isinstance(ext_id, bool) or not isinstance(ext_id, (int, np.integer)):
                raise EkfSlamError(f"landmark_ids[{i}] must be an int, got {ext_id!r}")
            ids.append(int(ext_id))
        if len(set(ids)) != len(ids):
            raise EkfSlamError(f"landmark_ids contains duplicates in one scan: {ids}")
        return ids

    def _mahalanobis_all(self, z: FloatArray) -> FloatArray:
        """Squared Mahalanobis distance of every observation to every landmark, (m, n). O(m n).

        Same S = H P H^T + R_obs as the update, written out per landmark: with
        u = l_j - (x, y), C = Cov(u), c = Cov(u, psi), d = (dx, dy), d' = (-dy, dx):
        S_rr = d C d^T / q,  S_rb = d C d'^T / (r q) - d.c / r,
        S_bb = d' C d'^T / q^2 - 2 d'.c / q + P_psipsi, plus R_obs on the diagonal.
        """
        n = self.num_landmarks
        x, P = self._x, self._P
        px, py, psi = x[:POSE_DIM].tolist()
        lm = x[POSE_DIM:].reshape(n, LANDMARK_DIM)
        dx, dy = lm[:, 0] - px, lm[:, 1] - py
        q = dx * dx + dy * dy
        observable = q > _MIN_PREDICTED_RANGE_M**2
        q = np.where(observable, q, 1.0)
        r = np.sqrt(q)
        diag = np.diagonal(P)
        cross = P[POSE_DIM:, :POSE_DIM].reshape(n, LANDMARK_DIM, POSE_DIM)  # Cov(l_j, pose)
        (p00, p01, p02), (_, p11, p12), (_, _, p22) = P[:POSE_DIM, :POSE_DIM].tolist()
        c_xx = diag[POSE_DIM::2] - 2.0 * cross[:, 0, 0] + p00
        c_yy = diag[POSE_DIM + 1 :: 2] - 2.0 * cross[:, 1, 1] + p11
        c_xy = np.diagonal(P, 1)[POSE_DIM::2] - cross[:, 0, 1] - cross[:, 1, 0] + p01
        c_x = cross[:, 0, 2] - p02
        c_y = cross[:, 1, 2] - p12
        dcd = dx * dx * c_xx + 2.0 * dx * dy * c_xy + dy * dy * c_yy
        pcp = dy * dy * c_xx - 2.0 * dx * dy * c_xy + dx * dx * c_yy
        dcp = dx * dy * (c_yy - c_xx) + (dx * dx - dy * dy) * c_xy
        s_rr = dcd / q + self._r_range_m2
        s_rb = dcp / (r * q) - (dx * c_x + dy * c_y) / r
        s_bb = pcp / (q * q) - 2.0 * (dx * c_y - dy * c_x) / q + p22 + self._r_bearing_rad2
        det = s_rr * s_bb - s_rb * s_rb
        nu_r = z[:, 0:1] - r
        nu_b = _wrap_angles(z[:, 1:2] - (np.arctan2(dy, dx) - psi))
        d2 = (nu_r * nu_r * s_bb - 2.0 * nu_r * nu_b * s_rb + nu_b * nu_b * s_rr) / det
        d2[:, ~observable] = np.inf
        result: FloatArray = d2
        return result

    def _associate(self, z: FloatArray) -> tuple[dict[int, int], list[int], int]:
        """Unknown correspondences: gate, greedy nearest-first, one observation per landmark.

        Returns (observation -> landmark matches, new-landmark candidates, rejected count).
        """
        num_obs = z.shape[0]
        if self.num_landmarks == 0:
            return {}, list(range(num_obs)), 0
        d2 = self._mahalanobis_all(z)
        obs_idx, lm_idx = np.nonzero(d2 <= self._config.association_gate)
        matches: dict[int, int] = {}
        taken: set[int] = set()
        for k in np.argsort(d2[obs_idx, lm_idx], kind="stable").tolist():
            i, j = int(obs_idx[k]), int(lm_idx[k])
            if i not in matches and j not in taken:
                matches[i] = j
                taken.add(j)
        new_candidates: list[int] = []
        rejected = 0
        new_gate = self._config.new_landmark_gate
        for i, min_d2 in enumerate(d2.min(axis=1).tolist()):
            if i in matches:
                continue
            if min_d2 > new_gate:
                new_candidates.append(i)
            else:  # between the gates, or its landmark was taken by a nearer observation
                rejected += 1
        return matches, new_candidates, rejected

    def _sparse_innovation(
        self, z_r: float, z_b: float, j: int
    ) -> tuple[FloatArray, FloatArray, tuple[float, float, float]] | None:
        """Innovation nu (eqs. 39-40, bearing wrapped), H P (2, dim) and S^-1 for landmark j.

        H is non-zero only on columns [x, y, psi, x_j, y_j]; since P is symmetric,
        H P = H_sparse (2, 5) @ P[those 5 rows] -- O(n), never a (2, dim) H.
        S = H P H^T + R_obs then needs only the 5 matching columns of H P.
        Returns None if the landmark sits on the pose (eqs. 39-40 singular).
        """
        col = POSE_DIM + LANDMARK_DIM * j
        px, py, psi = self._x[:POSE_DIM].tolist()
        lx, ly = self._x[col : col + LANDMARK_DIM].tolist()
        dx, dy = lx - px, ly - py
        q = dx * dx + dy * dy
        r = math.sqrt(q)
        if r < _MIN_PREDICTED_RANGE_M:
            return None
        # H = [[-a0, -a1, 0, a0, a1], [-b0, -b1, -1, b0, b1]] on columns (x, y, psi, x_j, y_j)
        a0, a1, b0, b1 = dx / r, dy / r, -dy / q, dx / q
        h = np.array(((-a0, -a1, 0.0, a0, a1), (-b0, -b1, -1.0, b0, b1)))
        hp = h @ self._P[(0, 1, 2, col, col + 1), :]
        (hp0x, hp0y, hp0p), (hp1x, hp1y, hp1p) = hp[:, :POSE_DIM].tolist()
        (hp0lx, hp0ly), (hp1lx, hp1ly) = hp[:, col : col + LANDMARK_DIM].tolist()
        s00 = a0 * (hp0lx - hp0x) + a1 * (hp0ly - hp0y) + self._r_range_m2
        s01 = b0 * (hp0lx - hp0x) + b1 * (hp0ly - hp0y) - hp0p
        s10 = a0 * (hp1lx - hp1x) + a1 * (hp1ly - hp1y)
        s11 = b0 * (hp1lx - hp1x) + b1 * (hp1ly - hp1y) - hp1p + self._r_bearing_rad2
        s_inv = _inv_sym2(s00, 0.5 * (s01 + s10), s11)
        nu = np.array((z_r - r, wrap_angle(z_b - math.atan2(dy, dx) + psi)))
        return nu, hp, s_inv

    @staticmethod
    def _nis(nu: FloatArray, s_inv: tuple[float, float, float]) -> float:
        n0, n1 = nu.tolist()
        i00, i01, i11 = s_inv
        return float(n0 * n0 * i00 + 2.0 * n0 * n1 * i01 + n1 * n1 * i11)

    def _mahalanobis_sq(self, z_r: float, z_b: float, j: int) -> float | None:
        terms = self._sparse_innovation(z_r, z_b, j)
        return None if terms is None else self._nis(terms[0], terms[2])

    def _update_one(self, z_r: float, z_b: float, j: int) -> float | None:
        """Make one sequential EKF update with landmark j; return its NIS. O(n^2)."""
        terms = self._sparse_innovation(z_r, z_b, j)
        if terms is None:
            return None
        nu, hp, s_inv = terms
        self._apply_gain(nu, hp, s_inv)
        return self._nis(nu, s_inv)

    def _apply_gain(self, nu: FloatArray, hp: FloatArray,
                    s_inv: tuple[float, float, float]) -> None:
        """Correct with innovation ``nu``, ``H P`` (2, dim) and S^-1 (i00, i01, i11).

        ``x += K nu`` (heading wrapped) and ``P -= K S K^T = (H P)^T S^-1 (H P)``, with
        ``K^T = S^-1 H P``: one rank-2 downdate, O(n^2).
        """
        i00, i01, i11 = s_inv
        gain_t = np.array(((i00, i01), (i01, i11))) @ hp  # K^T = S^-1 H P, (2, dim)
        self._x += nu @ gain_t
        self._x[2] = wrap_angle(float(self._x[2]))
        self._P -= gain_t.T @ hp  # K S K^T = (H P)^T S^-1 (H P)

    def _add_landmark(self, z_r: float, z_b: float) -> int:
        """Append landmark g(pose, z) with full cross-covariance (Gx, Gz Jacobians of g)."""
        x, P = self._x, self._P
        dim = x.shape[0]
        px, py, psi = float(x[0]), float(x[1]), float(x[2])
        c, s = math.cos(psi + z_b), math.sin(psi + z_b)
        g_pose = np.array([[1.0, 0.0, -z_r * s], [0.0, 1.0, z_r * c]])
        g_obs = np.array([[c, -z_r * s], [s, z_r * c]])
        p_l_all = g_pose @ P[:POSE_DIM, :]  # (2, dim) = Gx P_r,all
        p_ll = p_l_all[:, :POSE_DIM] @ g_pose.T + g_obs @ self._r_obs @ g_obs.T
        new_p = np.empty((dim + LANDMARK_DIM, dim + LANDMARK_DIM))
        new_p[:dim, :dim] = P
        new_p[dim:, :dim] = p_l_all
        new_p[:dim, dim:] = p_l_all.T
        new_p[dim:, dim:] = 0.5 * (p_ll + p_ll.T)
        self._P = new_p
        self._x = np.concatenate([x, [px + z_r * c, py + z_r * s]])
        self._sightings.append(1)
        self._last_seen.append(self._scan)
        return self.num_landmarks - 1
