"""Two-track crawler dynamics (paper eqs. 1-2) with Coulomb standstill, and track odometry.

Pure core: no rclpy. Track 1 is the left track, track 2 the right one: positive
``F1 - F2`` turns the rover toward negative yaw (eq. 2), as NOTES.md reads it.

State ``(x, y, psi, v, omega)``: map position [m], yaw [rad, wrapped to (-pi, pi]],
body-forward speed ``x_b_dot`` [m/s], yaw rate [rad/s]. Kinematics without lateral slip:
``x_dot = v cos(psi)``, ``y_dot = v sin(psi)``.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple

import numpy as np

from rover_common.angles import wrap_angle
from rover_sim.terrain import ResistanceField


class DynamicsError(ValueError):
    """Invalid rover parameters, state or command."""


def _finite(name: str, value: float) -> float:
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise DynamicsError(f'{name} must be a finite number, got {value!r}')
    return float(value)


def _positive(name: str, value: float) -> float:
    if _finite(name, value) <= 0.0:
        raise DynamicsError(f'{name} must be > 0, got {value!r}')
    return float(value)


@dataclass(frozen=True, kw_only=True)
class RoverParameters:
    """Table I of the paper (m, J, l, b), plus our slip model (a on normal/rough ground).

    Every field is required: the defaults are in ``rover_sim.settings.SIM_SPECS`` only
    (``rover_sim.settings.default_rover_parameters()`` builds them).
    """

    mass_kg: float
    inertia_kgm2: float
    half_length_l_m: float
    half_gauge_b_m: float
    slip_nominal: float
    slip_rough: float

    def __post_init__(self) -> None:
        _positive('mass_kg', self.mass_kg)
        _positive('inertia_kgm2', self.inertia_kgm2)
        _positive('half_length_l_m', self.half_length_l_m)
        _positive('half_gauge_b_m', self.half_gauge_b_m)
        for name in ('slip_nominal', 'slip_rough'):
            a = _finite(name, getattr(self, name))
            if not 0.0 <= a < 1.0:
                raise DynamicsError(f'{name} must be in [0, 1), got {a!r}')


class RoverState(NamedTuple):
    """Ground-truth rover state."""

    x_m: float
    y_m: float
    psi_rad: float
    v_mps: float
    omega_radps: float


class TrackInputs(NamedTuple):
    """Per-track thrusts [N]."""

    f1_n: float
    f2_n: float


def thrusts_from_force_moment(*, u_c_n: float, m_c_nm: float,
                              half_gauge_b_m: float) -> TrackInputs:
    """Invert eqs. (13) and (19): ``F1 = (U_c + M_c/b)/2``, ``F2 = (U_c - M_c/b)/2``."""
    return TrackInputs(0.5 * (u_c_n + m_c_nm / half_gauge_b_m),
                       0.5 * (u_c_n - m_c_nm / half_gauge_b_m))


def slip_ratio(roughness: float, rover: RoverParameters) -> float:
    """Our slip model: ``a = a_nom + (a_rough - a_nom) * min(1, roughness)``."""
    return rover.slip_nominal + (rover.slip_rough - rover.slip_nominal) * min(1.0, roughness)


def drive_force(f1_n: float, f2_n: float, a1: float, a2: float) -> float:
    """Net tractive force of eq. (1) without resistance: ``(F1+F2) - (a1 F1 + a2 F2)`` [N]."""
    return (1.0 - a1) * f1_n + (1.0 - a2) * f2_n


def yaw_acceleration(*, f1_n: float, f2_n: float, a1: float, a2: float,
                     rover: RoverParameters) -> float:
    """Eq. (2): ``psi_ddot = (b/J) {(a1 F1 - a2 F2) - (F1 - F2)}`` [rad/s^2]."""
    return rover.half_gauge_b_m / rover.inertia_kgm2 * ((a1 * f1_n - a2 * f2_n) - (f1_n - f2_n))


def forward_acceleration(*, v_mps: float, drive_n: float, resistance_n: float,
                         mass_kg: float) -> float:
    """Eq. (1) with Coulomb friction: ``m x_b_ddot = -R_x sgn(x_b_dot) + drive`` [m/s^2].

    At standstill (``v == 0``) the resistance is static friction: it cancels the drive
    when ``|drive| <= R_x`` (the rover stays at rest) and opposes it otherwise.
    """
    if v_mps > 0.0:
        return (drive_n - resistance_n) / mass_kg
    if v_mps < 0.0:
        return (drive_n + resistance_n) / mass_kg
    if abs(drive_n) <= resistance_n:
        return 0.0
    return (drive_n - math.copysign(resistance_n, drive_n)) / mass_kg


class CrawlerDynamics:
    """Integrates eqs. (1)-(2) over one control period at a finer internal step."""

    def __init__(self, *, rover: RoverParameters, field: ResistanceField,
                 substeps: int) -> None:
        if not isinstance(substeps, int) or substeps < 1:
            raise DynamicsError(f'substeps must be an integer >= 1, got {substeps!r}')
        self.rover = rover
        self.field = field
        self.substeps = substeps

    def track_slips(self, state: RoverState) -> tuple[float, float]:
        """Slip ratios (a1, a2) at the left and right track centres."""
        b = self.rover.half_gauge_b_m
        nx, ny = -math.sin(state.psi_rad) * b, math.cos(state.psi_rad) * b  # left normal
        a1 = slip_ratio(self.field.roughness(state.x_m + nx, state.y_m + ny), self.rover)
        a2 = slip_ratio(self.field.roughness(state.x_m - nx, state.y_m - ny), self.rover)
        return a1, a2

    def step(self, state: RoverState, inputs: TrackInputs, dt_s: float) -> RoverState:
        """Advance ``state`` by ``dt_s`` holding ``inputs`` (zero-order hold)."""
        f1 = _finite('F1', inputs.f1_n)
        f2 = _finite('F2', inputs.f2_n)
        _positive('dt_s', dt_s)
        h = dt_s / self.substeps
        x, y, psi, v, w = state
        m = self.rover.mass_kg
        for _ in range(self.substeps):
            a1, a2 = self.track_slips(RoverState(x, y, psi, v, w))
            resistance = self.field.resistance(x, y)
            drive = drive_force(f1, f2, a1, a2)
            acc = forward_acceleration(v_mps=v, drive_n=drive, resistance_n=resistance,
                                       mass_kg=m)
            v_new = v + h * acc
            if v != 0.0 and v_new * v <= 0.0:
                # Coulomb friction cannot reverse the motion: stop exactly at zero.
                v_new = 0.0
            w_new = w + h * yaw_acceleration(f1_n=f1, f2_n=f2, a1=a1, a2=a2, rover=self.rover)
            psi_new = psi + 0.5 * h * (w + w_new)          # trapezoid on yaw
            v_mid = 0.5 * (v + v_new)
            heading = 0.5 * (psi + psi_new)
            x += h * v_mid * math.cos(heading)
            y += h * v_mid * math.sin(heading)
            psi, v, w = psi_new, v_new, w_new
        return RoverState(x, y, wrap_angle(psi), v, w)

    def true_disturbance(self, state: RoverState, inputs: TrackInputs) -> float:
        """Return the true ``z_t1`` of eq. (12) with the 1/m of NOTES.

        ``z_t1 = (-R_x sgn(v) - (a1 F1 + a2 F2)) / m``.
        """
        a1, a2 = self.track_slips(state)
        drive = drive_force(inputs.f1_n, inputs.f2_n, a1, a2)
        acc = forward_acceleration(v_mps=state.v_mps, drive_n=drive,
                                   resistance_n=self.field.resistance(state.x_m, state.y_m),
                                   mass_kg=self.rover.mass_kg)
        return acc - (inputs.f1_n + inputs.f2_n) / self.rover.mass_kg


@dataclass(frozen=True, kw_only=True)
class OdometryNoise:
    """Noise of the track odometry (ours; the paper gives none), std of white noise."""

    speed_std_mps: float
    yaw_rate_std_radps: float

    def __post_init__(self) -> None:
        for name in ('speed_std_mps', 'yaw_rate_std_radps'):
            if _finite(name, getattr(self, name)) < 0.0:
                raise DynamicsError(f'{name} must be >= 0')


class Odometry(NamedTuple):
    """Measured body-forward speed and yaw rate (track odometry)."""

    speed_mps: float
    yaw_rate_radps: float


def measure_odometry(state: RoverState, noise: OdometryNoise,
                     rng: np.random.Generator) -> Odometry:
    """Track odometry: true ``(v, omega)`` plus white Gaussian noise (two draws per call)."""
    n_v, n_w = rng.standard_normal(2)
    return Odometry(state.v_mps + noise.speed_std_mps * float(n_v),
                    state.omega_radps + noise.yaw_rate_std_radps * float(n_w))
