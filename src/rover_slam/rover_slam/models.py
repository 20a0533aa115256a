"""EKF-SLAM models (paper eqs. 37-43): motion, observation, their Jacobians (pure numpy).

The filter's state is ``x = [x, y, psi, x_1, y_1, ..., x_n, y_n]`` in the map frame (m, m,
rad, then landmark positions in m) with covariance ``P``; heading and bearings are wrapped
to (-pi, pi]. This module holds what does not depend on the map: the motion model of eq. 38
and its noise Q_k, the range/bearing model of eqs. 39-40 and its inverse, the observation
model linearised on the state (sparse H) with the correction it gives, and the checks of
these inputs. The design (discretisation, process noise, sparsity) is in docs/design.md.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from enum import Enum
from typing import Final

import numpy as np
from numpy.typing import ArrayLike, NDArray

from rover_common.angles import wrap_angle_slam

FloatArray = NDArray[np.float64]

POSE_DIM: Final[int] = 3
LANDMARK_DIM: Final[int] = 2
OBS_DIM: Final[int] = 2
# Below this predicted range (m) eqs. 39-40 are singular; such a pair is never matched.
MIN_PREDICTED_RANGE_M: Final[float] = 1e-6


class EkfSlamError(ValueError):
    """Bad input to the EKF-SLAM core (configuration, controls or observations)."""


class ProcessNoiseModel(str, Enum):
    """How the per-step pose noise Q_k of the prediction (eq. 37) is formed."""

    ODOMETRY = "odometry"  # ours (default): G_u diag(sigma_V^2, sigma_omega^2) G_u^T + floor dt
    TABLE3 = "table3"  # paper: fixed Q_sys = Table III's diag, added once per step


class Linearization(str, Enum):
    """Where the Jacobians of the prediction (F) and of the update (H) are evaluated."""

    CURRENT = "current"  # paper (standard EKF): at the current estimate
    FIRST_ESTIMATES = "first_estimates"  # ours (default): FEJ-EKF, Huang et al. 2008/2010


class MotionDiscretization(str, Enum):
    """How eq. 38 integrates the odometry over one sampling interval [t_k-1, t_k]."""

    MIDPOINT = "midpoint"  # ours (default): mean of the odometry at t_k-1 and t_k, mid heading
    EULER = "euler"  # paper, eq. 38 as printed: odometry at t_k-1, heading at t_k-1


# --------------------------------------------------------------------------- checks


def finite_float(name: str, value: object) -> float:
    """Return ``value`` as a finite float; EkfSlamError naming ``name`` otherwise."""
    if isinstance(value, bool) or not isinstance(value, (int, float, np.integer, np.floating)):
        raise EkfSlamError(f"{name} must be a real number, got {type(value).__name__} {value!r}")
    result = float(value)
    if not math.isfinite(result):
        raise EkfSlamError(f"{name} must be finite, got {result!r}")
    return result


def finite_vector(name: str, value: ArrayLike, size: int) -> FloatArray:
    """Return ``value`` as a finite float vector of length ``size``; EkfSlamError otherwise."""
    try:
        array = np.asarray(value, dtype=np.float64)
    except (TypeError, ValueError) as exc:
        raise EkfSlamError(f"{name} must be a numeric vector of length {size}: {exc}") from exc
    if array.shape != (size,):
        raise EkfSlamError(f"{name} must have shape ({size},), got {array.shape}")
    if not np.all(np.isfinite(array)):
        raise EkfSlamError(f"{name} must be finite, got {array.tolist()}")
    return array


def positive_diag(name: str, value: object, size: int) -> tuple[float, ...]:
    """Return ``size`` positive variances from a tuple or list; EkfSlamError otherwise."""
    if not isinstance(value, (tuple, list)) or len(value) != size:
        raise EkfSlamError(f"{name} must be a tuple of {size} variances, got {value!r}")
    entries = tuple(finite_float(f"{name}[{i}]", v) for i, v in enumerate(value))
    for i, variance in enumerate(entries):
        if variance <= 0.0:
            raise EkfSlamError(f"{name}[{i}] must be a positive variance, got {variance!r}")
    return entries


def nonnegative_stds(name: str, value: object, size: int) -> tuple[float, ...]:
    """Return ``size`` standard deviations >= 0 from a tuple or list; EkfSlamError otherwise."""
    if not isinstance(value, (tuple, list)) or len(value) != size:
        raise EkfSlamError(f"{name} must be a tuple of {size} standard deviations, got {value!r}")
    entries = tuple(finite_float(f"{name}[{i}]", v) for i, v in enumerate(value))
    for i, std in enumerate(entries):
        if std < 0.0:
            raise EkfSlamError(f"{name}[{i}] must be a standard deviation >= 0, got {std!r}")
    return entries


def inv_sym2(s00: float, s01: float, s11: float) -> tuple[float, float, float]:
    """Inverse of the symmetric 2x2 innovation covariance [[s00, s01], [s01, s11]]."""
    det = s00 * s11 - s01 * s01
    if not (det > 0.0 and s00 > 0.0 and math.isfinite(det)):
        raise EkfSlamError(
            f"innovation covariance is not positive definite (det={det!r}); the filter diverged"
        )
    return s11 / det, -s01 / det, s00 / det


def check_noise(
    *,
    process_noise_model: object,
    motion_discretization: object,
    odometry_noise_std: object,
    model_error_std: object,
    system_noise_cov_diag: object,
    observation_noise_cov_diag: object,
) -> dict[str, object]:
    """Return the models' settings of ``EkfSlamConfig`` checked and normalised, by field name.

    Raises EkfSlamError naming the first bad one.
    """
    try:
        process = ProcessNoiseModel(process_noise_model)
    except ValueError as exc:
        known = ", ".join(repr(m.value) for m in ProcessNoiseModel)
        raise EkfSlamError(
            f"process_noise_model must be one of {known}, got {process_noise_model!r}"
        ) from exc
    try:
        discretization = MotionDiscretization(motion_discretization)
    except ValueError as exc:
        known = ", ".join(repr(m.value) for m in MotionDiscretization)
        raise EkfSlamError(
            f"motion_discretization must be one of {known}, got {motion_discretization!r}"
        ) from exc
    return {
        "process_noise_model": process,
        "motion_discretization": discretization,
        "odometry_noise_std": nonnegative_stds("odometry_noise_std", odometry_noise_std, 2),
        "model_error_std": nonnegative_stds("model_error_std", model_error_std, 3),
        "system_noise_cov_diag": positive_diag(
            "system_noise_cov_diag", system_noise_cov_diag, POSE_DIM
        ),
        "observation_noise_cov_diag": positive_diag(
            "observation_noise_cov_diag", observation_noise_cov_diag, OBS_DIM
        ),
    }


# --------------------------------------------------------------------------- models


def motion_increments(
    speed_mps: float, yaw_rate_radps: float, dt_s: float
) -> tuple[float, float]:
    """Validate the inputs; return (T V in m, T omega in rad) of eq. 38."""
    speed = finite_float("speed_mps", speed_mps)
    yaw_rate = finite_float("yaw_rate_radps", yaw_rate_radps)
    dt = finite_float("dt_s", dt_s)
    if dt <= 0.0:
        raise EkfSlamError(f"dt_s must be > 0 s, got {dt!r}")
    return dt * speed, dt * yaw_rate


def travel_heading(psi_rad: float, turn_rad: float, midpoint: bool) -> float:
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
    x, y, psi = finite_vector("pose", pose, POSE_DIM)
    step_m, turn_rad = motion_increments(speed_mps, yaw_rate_radps, dt_s)
    h = travel_heading(float(psi), turn_rad, midpoint)
    return np.array(
        [x + step_m * math.cos(h), y + step_m * math.sin(h), wrap_angle_slam(psi + turn_rad)]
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
    psi = float(finite_vector("pose", pose, POSE_DIM)[2])
    step_m, turn_rad = motion_increments(speed_mps, yaw_rate_radps, dt_s)
    h = travel_heading(psi, turn_rad, midpoint)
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
    psi = float(finite_vector("pose", pose, POSE_DIM)[2])
    step_m, turn_rad = motion_increments(speed_mps, yaw_rate_radps, dt_s)
    dt = float(dt_s)
    h = travel_heading(psi, turn_rad, midpoint)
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
    x, y, psi = finite_vector("pose", pose, POSE_DIM)
    lx, ly = finite_vector("landmark", landmark, LANDMARK_DIM)
    dx, dy = lx - x, ly - y
    return np.array([math.hypot(dx, dy), wrap_angle_slam(math.atan2(dy, dx) - psi)])


def observation_jacobian(pose: ArrayLike, landmark: ArrayLike) -> tuple[FloatArray, FloatArray]:
    """Jacobians of eqs. 39-40: (dh/dpose (2, 3), dh/dlandmark (2, 2)).

    All other columns of the full H are zero (the sparsity the update uses).
    """
    x, y, psi = finite_vector("pose", pose, POSE_DIM)
    lx, ly = finite_vector("landmark", landmark, LANDMARK_DIM)
    dx, dy = lx - x, ly - y
    q = dx * dx + dy * dy
    r = math.sqrt(q)
    if r < MIN_PREDICTED_RANGE_M:
        raise EkfSlamError(f"landmark coincides with the pose (range {r!r} m): Jacobian undefined")
    h_landmark = np.array([[dx / r, dy / r], [-dy / q, dx / q]])
    h_pose = np.array([[-dx / r, -dy / r, 0.0], [dy / q, -dx / q, -1.0]])
    return h_pose, h_landmark


def inverse_observation(pose: ArrayLike, observation: ArrayLike) -> FloatArray:
    """Inverse of eqs. 39-40: landmark ``[x + r cos(psi + b), y + r sin(psi + b)]`` (m)."""
    x, y, psi = finite_vector("pose", pose, POSE_DIM)
    r, b = finite_vector("observation", observation, OBS_DIM)
    angle = psi + b
    return np.array([x + r * math.cos(angle), y + r * math.sin(angle)])


def inverse_observation_jacobians(
    pose: ArrayLike, observation: ArrayLike
) -> tuple[FloatArray, FloatArray]:
    """Jacobians of :func:`inverse_observation`: (Gx = dg/dpose (2, 3), Gz = dg/dz (2, 2))."""
    _, _, psi = finite_vector("pose", pose, POSE_DIM)
    r, b = finite_vector("observation", observation, OBS_DIM)
    c, s = math.cos(psi + b), math.sin(psi + b)
    g_pose = np.array([[1.0, 0.0, -r * s], [0.0, 1.0, r * c]])
    g_obs = np.array([[c, -r * s], [s, r * c]])
    return g_pose, g_obs


# --------------------------------------------------------------------------- observations


@dataclass(frozen=True, kw_only=True)
class RangeBearing:
    """One observation in the sensor frame (= base_link), eq. 39.

    ``range_m`` > 0 in metres, ``bearing_rad`` in radians (wrapped on use).
    """

    range_m: float
    bearing_rad: float

    def __post_init__(self) -> None:
        range_m = finite_float("RangeBearing.range_m", self.range_m)
        bearing_rad = finite_float("RangeBearing.bearing_rad", self.bearing_rad)
        if range_m <= 0.0:
            raise EkfSlamError(f"RangeBearing.range_m must be > 0 m, got {range_m!r}")
        object.__setattr__(self, "range_m", range_m)
        object.__setattr__(self, "bearing_rad", bearing_rad)


def validate_observations(observations: Sequence[RangeBearing]) -> FloatArray:
    """Return the (m, 2) observations (range m, bearing rad wrapped); EkfSlamError if bad."""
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
            range_m = finite_float(f"observations[{i}].range_m", range_m)
            bearing_rad = finite_float(f"observations[{i}].bearing_rad", bearing_rad)
            if range_m <= 0.0:
                raise EkfSlamError(f"observations[{i}].range_m must be > 0 m, got {range_m!r}")
        z[i, 0] = range_m
        z[i, 1] = wrap_angle_slam(bearing_rad)
    return z


# --------------------------------------------------------------------------- on the state


def sparse_innovation(
    x: FloatArray,
    P: FloatArray,
    z_r: float,
    z_b: float,
    j: int,
    *,
    r_range_m2: float,
    r_bearing_rad2: float,
    linearize_at: tuple[float, float, float, float] | None = None,
) -> tuple[FloatArray, FloatArray, tuple[float, float, float]] | None:
    """Innovation nu (eqs. 39-40, bearing wrapped), H P (2, dim) and S^-1 for landmark j.

    H is non-zero only on columns [x, y, psi, x_j, y_j]; since P is symmetric,
    H P = H_sparse (2, 5) @ P[those 5 rows] -- O(n), never a (2, dim) H.
    S = H P H^T + R_obs (diagonal ``r_range_m2``, ``r_bearing_rad2``) then needs only the
    5 matching columns of H P. Returns None if the landmark sits on the pose (eqs. 39-40
    singular). ``linearize_at`` = (x, y, x_j, y_j): H is evaluated there (FEJ: the predicted
    position and the landmark's first estimate) instead of at the current estimate; the
    innovation always uses the current estimate.
    """
    col = POSE_DIM + LANDMARK_DIM * j
    px, py, psi = x[:POSE_DIM].tolist()
    lx, ly = x[col : col + LANDMARK_DIM].tolist()
    dx, dy = lx - px, ly - py
    q = dx * dx + dy * dy
    r = math.sqrt(q)
    if r < MIN_PREDICTED_RANGE_M:
        return None
    hx, hy, hq, hr = dx, dy, q, r
    if linearize_at is not None:
        ox, oy, fx, fy = linearize_at
        hx, hy = fx - ox, fy - oy
        hq = hx * hx + hy * hy
        hr = math.sqrt(hq)
        if hr < MIN_PREDICTED_RANGE_M:
            return None
    # H = [[-a0, -a1, 0, a0, a1], [-b0, -b1, -1, b0, b1]] on columns (x, y, psi, x_j, y_j)
    a0, a1, b0, b1 = hx / hr, hy / hr, -hy / hq, hx / hq
    h = np.array(((-a0, -a1, 0.0, a0, a1), (-b0, -b1, -1.0, b0, b1)))
    hp = h @ P[(0, 1, 2, col, col + 1), :]
    (hp0x, hp0y, hp0p), (hp1x, hp1y, hp1p) = hp[:, :POSE_DIM].tolist()
    (hp0lx, hp0ly), (hp1lx, hp1ly) = hp[:, col : col + LANDMARK_DIM].tolist()
    s00 = a0 * (hp0lx - hp0x) + a1 * (hp0ly - hp0y) + r_range_m2
    s01 = b0 * (hp0lx - hp0x) + b1 * (hp0ly - hp0y) - hp0p
    s10 = a0 * (hp1lx - hp1x) + a1 * (hp1ly - hp1y)
    s11 = b0 * (hp1lx - hp1x) + b1 * (hp1ly - hp1y) - hp1p + r_bearing_rad2
    s_inv = inv_sym2(s00, 0.5 * (s01 + s10), s11)
    nu = np.array((z_r - r, wrap_angle_slam(z_b - math.atan2(dy, dx) + psi)))
    return nu, hp, s_inv


def nis(nu: FloatArray, s_inv: tuple[float, float, float]) -> float:
    """Return the normalised innovation squared ``nu^T S^-1 nu`` (S^-1 as (i00, i01, i11))."""
    n0, n1 = nu.tolist()
    i00, i01, i11 = s_inv
    return float(n0 * n0 * i00 + 2.0 * n0 * n1 * i01 + n1 * n1 * i11)


def apply_correction(
    x: FloatArray,
    P: FloatArray,
    nu: FloatArray,
    hp: FloatArray,
    s_inv: tuple[float, float, float],
) -> None:
    """Correct ``x`` and ``P`` in place with innovation ``nu``, ``H P`` (2, dim) and S^-1.

    ``x += K nu`` (heading wrapped) and ``P -= K S K^T = (H P)^T S^-1 (H P)``, with
    ``K^T = S^-1 H P``: one rank-2 downdate, O(n^2).
    """
    i00, i01, i11 = s_inv
    gain_t = np.array(((i00, i01), (i01, i11))) @ hp  # K^T = S^-1 H P, (2, dim)
    x += nu @ gain_t
    x[2] = wrap_angle_slam(float(x[2]))
    P -= gain_t.T @ hp  # K S K^T = (H P)^T S^-1 (H P)
