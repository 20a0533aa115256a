"""Dynamic-inversion (DI) controller of the crawler, paper eqs. (7)-(20), with LQR gains.

Pure core: no rclpy.

After inversion with the observer's estimates as feed-forward, both axes are double
integrators (eqs. 14, 20): ``e_ddot = v`` with ``v = -K [e, e_dot]``. K is a *discrete*
LQR gain (Table II: Q = diag[100 100], R = 1) for the zero-order-hold double integrator
at the 0.09 s control period; the continuous closed form is kept for reference and tests.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np
import scipy.linalg

from rover_common.angles import wrap_angle


class ControlError(ValueError):
    """Invalid controller configuration or input."""


def lqr_gain_continuous_double_integrator(q_pos: float, q_vel: float,
                                          r: float) -> tuple[float, float]:
    """Closed-form continuous LQR gain for ``e_ddot = v``.

    ``K = [sqrt(q1/r), sqrt(q2/r + 2 sqrt(q1/r))]``.
    """
    k1 = math.sqrt(q_pos / r)
    return k1, math.sqrt(q_vel / r + 2.0 * k1)


def double_integrator_zoh(dt_s: float) -> tuple[np.ndarray, np.ndarray]:
    """ZOH discretisation of eq. (14)/(20): ``A = [[1, dT], [0, 1]]``, ``B = [dT^2/2, dT]``."""
    return np.array([[1.0, dt_s], [0.0, 1.0]]), np.array([[0.5 * dt_s * dt_s], [dt_s]])


def lqr_gain_discrete(a: np.ndarray, b: np.ndarray, q_diag: Sequence[float],
                      r: float) -> tuple[float, float]:
    """Discrete LQR: ``K = (R + B^T P B)^-1 B^T P A`` with P from the DARE."""
    q = np.diag(np.asarray(q_diag, dtype=float))
    rr = np.array([[float(r)]])
    p = scipy.linalg.solve_discrete_are(a, b, q, rr)
    k = np.linalg.solve(rr + b.T @ p @ b, b.T @ p @ a).reshape(2)
    return float(k[0]), float(k[1])


def body_frame_error(*, x_m: float, y_m: float, psi_rad: float, x_c_m: float,
                     y_c_m: float) -> tuple[float, float]:
    """Eqs. (7), (9)-(10): ``x_be = C^{B/I}(psi) (x - x_c)``; returns (forward, lateral) [m]."""
    ex, ey = x_m - x_c_m, y_m - y_c_m
    c, s = math.cos(psi_rad), math.sin(psi_rad)
    return c * ex + s * ey, -s * ex + c * ey


def heading_error(psi_rad: float, psi_c_rad: float) -> float:
    """Eq. (15), wrapped to (-pi, pi]: ``psi_e = psi - psi_c``."""
    return wrap_angle(psi_rad - psi_c_rad)


def translational_force(*, mass_kg: float, z_t1_hat: float, v_t: float) -> float:
    """Eq. (13): ``U_c = F1 + F2 = m (-z_t1_hat + v_t)`` [N]."""
    return mass_kg * (-z_t1_hat + v_t)


def rotational_moment(*, inertia_kgm2: float, z_r1_hat: float, v_r: float) -> float:
    """Eq. (19): ``M_c = b (F1 - F2) = -J (-z_r1_hat + v_r)`` [N m]."""
    return -inertia_kgm2 * (-z_r1_hat + v_r)


@dataclass(frozen=True, kw_only=True)
class ControllerConfig:
    """Controller parameters; every field is required.

    The defaults are those of ``rover_control.settings.CONTROLLER_SPECS``, defined there once
    (``default_config()`` builds them).
    """

    mass_kg: float                   # paper Table I: m
    inertia_kgm2: float              # paper Table I: J
    half_gauge_b_m: float            # paper Table I: b (2b = track gauge)
    dt_s: float                      # paper Table II: control period
    lqr_q: tuple[float, float]       # paper Table II: LQR state weights
    lqr_r: float                     # paper Table II: LQR input weight
    max_track_thrust_n: float        # ours: per-track thrust limit |F_i|

    def __post_init__(self) -> None:
        for name in ('mass_kg', 'inertia_kgm2', 'half_gauge_b_m', 'dt_s', 'lqr_r',
                     'max_track_thrust_n'):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0.0:
                raise ControlError(f'{name} must be a finite number > 0, got {v!r}')
        if len(self.lqr_q) != 2 or not all(math.isfinite(q) and q >= 0.0 for q in self.lqr_q):
            raise ControlError(f'lqr_q must be two finite weights >= 0, got {self.lqr_q!r}')


class ThrustCommand(NamedTuple):
    """Controller output."""

    u_c_n: float     # U_c = F1 + F2 [N]
    m_c_nm: float    # M_c = b (F1 - F2) [N m]
    f1_n: float      # left track thrust [N]
    f2_n: float      # right track thrust [N]
    v_t: float       # new translational input [m/s^2]
    v_r: float       # new rotational input [rad/s^2]
    saturated: bool


def saturate_tracks(*, u_c_n: float, m_c_nm: float, half_gauge_b_m: float,
                    max_thrust_n: float) -> tuple[float, float, bool]:
    """Limit ``|F_i| <= F_max``, the turning moment first; returns (U_c, M_c, saturated)."""
    b = half_gauge_b_m
    diff = m_c_nm / b                       # F1 - F2
    diff_lim = max(-2.0 * max_thrust_n, min(2.0 * max_thrust_n, diff))
    room = 2.0 * max_thrust_n - abs(diff_lim)  # |U_c| + |F1-F2| <= 2 F_max
    u_lim = max(-room, min(room, u_c_n))
    saturated = (diff_lim != diff) or (u_lim != u_c_n)
    return u_lim, diff_lim * b, saturated


class DiController:
    """Eqs. (13), (19) with LQR outer loops and observer feed-forward."""

    def __init__(self, *, config: ControllerConfig) -> None:
        self.config = config
        a, b = double_integrator_zoh(config.dt_s)
        self.gain = lqr_gain_discrete(a, b, config.lqr_q, config.lqr_r)

    def compute(self, *, x_m: float, y_m: float, psi_rad: float, speed_mps: float,
                yaw_rate_radps: float, x_c_m: float, y_c_m: float, psi_c_rad: float,
                z_t1_hat: float, z_r1_hat: float, hold: bool = False) -> ThrustCommand:
        """One control step. ``hold`` (goal reached) commands zero rates with feed-forward off."""
        values = (x_m, y_m, psi_rad, speed_mps, yaw_rate_radps, x_c_m, y_c_m, psi_c_rad,
                  z_t1_hat, z_r1_hat)
        if not all(math.isfinite(v) for v in values):
            raise ControlError(f'controller inputs must be finite, got {values!r}')
        cfg = self.config
        k1, k2 = self.gain
        if hold:
            v_t = -k2 * speed_mps
            v_r = -k2 * yaw_rate_radps
            u_c = cfg.mass_kg * v_t
            m_c = -cfg.inertia_kgm2 * v_r
        else:
            # (8): x_c is treated as constant, so the error rate is the body speed.
            e_fwd, _ = body_frame_error(x_m=x_m, y_m=y_m, psi_rad=psi_rad, x_c_m=x_c_m,
                                        y_c_m=y_c_m)
            v_t = -(k1 * e_fwd + k2 * speed_mps)                   # LQR on (14)
            psi_e = heading_error(psi_rad, psi_c_rad)
            v_r = -(k1 * psi_e + k2 * yaw_rate_radps)              # LQR on (20)
            u_c = translational_force(mass_kg=cfg.mass_kg, z_t1_hat=z_t1_hat, v_t=v_t)
            m_c = rotational_moment(inertia_kgm2=cfg.inertia_kgm2, z_r1_hat=z_r1_hat, v_r=v_r)
        u_c, m_c, sat = saturate_tracks(u_c_n=u_c, m_c_nm=m_c, half_gauge_b_m=cfg.half_gauge_b_m,
                                        max_thrust_n=cfg.max_track_thrust_n)
        b = cfg.half_gauge_b_m
        return ThrustCommand(u_c, m_c, 0.5 * (u_c + m_c / b), 0.5 * (u_c - m_c / b), v_t, v_r, sat)
