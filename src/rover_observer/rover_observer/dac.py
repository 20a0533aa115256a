"""DAC (disturbance accommodating) observers, eqs. (29)-(31), and the rough-terrain detector.

Pure core: no rclpy.

Disturbance model (29): ``z_dot_1 = z_2``, ``z_dot_2 = 0``. Zero-order-hold discretisation
with period ``dT`` gives the observer (30)::

    x_hat(k+1) = A x_hat(k) + B g u(k) + L (y(k) - C x_hat(k))
    A = [[1, dT, dT^2/2], [0, 1, dT], [0, 0, 1]],  B = [dT, 0, 0]^T,  C = [1, 0, 0]

Translational twin: state ``[v_b, z_t1, z_t2]``, ``g u = (F1 + F2)/m`` (U_c/m), y = measured
forward speed. Rotational twin (31): state ``[psi_dot, z_r1, z_r2]``, ``g u = -(b/J)(F1 - F2)
= -M_c/J`` (the sign of eq. 17), y = measured yaw rate. L comes from a discrete LQR on the
dual system (Table IV: Q = diag[1 100 1], R = 1), i.e. the steady-state Kalman predictor gain.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np
import scipy.linalg


class ObserverError(ValueError):
    """Invalid observer configuration or input."""


def dac_matrices(dt_s: float) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Return A, B, C of eq. (30) for sampling time ``dt_s``."""
    if not math.isfinite(dt_s) or dt_s <= 0.0:
        raise ObserverError(f'dt_s must be a finite number > 0, got {dt_s!r}')
    a = np.array([[1.0, dt_s, 0.5 * dt_s * dt_s], [0.0, 1.0, dt_s], [0.0, 0.0, 1.0]])
    b = np.array([dt_s, 0.0, 0.0])
    c = np.array([1.0, 0.0, 0.0])
    return a, b, c


def observer_gain_dual_lqr(a: np.ndarray, c: np.ndarray, q_diag: Sequence[float],
                           r: float) -> np.ndarray:
    """Observer gain L of eq. (30) from discrete LQR on the dual system ``(A^T, C^T)``.

    Solves the DARE ``P = A P A^T - A P C^T (C P C^T + R)^-1 C P A^T + Q`` and returns the
    predictor gain ``L = A P C^T (C P C^T + R)^-1`` (shape (3,)), so that ``A - L C`` is stable.
    """
    q = np.diag(np.asarray(q_diag, dtype=float))
    if q.shape != (3, 3) or not np.all(np.isfinite(q)) or np.any(np.diag(q) < 0.0):
        raise ObserverError(f'Q must be 3 finite non-negative weights, got {q_diag!r}')
    if not math.isfinite(r) or r <= 0.0:
        raise ObserverError(f'R must be a finite number > 0, got {r!r}')
    c2 = c.reshape(1, 3)
    p = scipy.linalg.solve_discrete_are(a.T, c2.T, q, np.array([[r]]))
    s = float((c2 @ p @ c2.T)[0, 0]) + r
    gain: np.ndarray = (a @ p @ c2.T / s).reshape(3)
    return gain


class DacEstimate(NamedTuple):
    """Observer state: measured-channel estimate and the two disturbance states."""

    rate: float   # v_b_hat [m/s] or psi_dot_hat [rad/s]
    z1: float     # z_t1_hat [m/s^2] or z_r1_hat [rad/s^2]
    z2: float     # z_t2_hat [m/s^3] or z_r2_hat [rad/s^3]


class DacObserver:
    """One DAC observer (eq. 30 or 31)."""

    def __init__(self, *, dt_s: float, input_gain: float, q_diag: Sequence[float], r: float,
                 initial_state: Sequence[float] = (0.0, 0.0, 0.0)) -> None:
        if not math.isfinite(input_gain) or input_gain == 0.0:
            raise ObserverError(f'input_gain must be finite and non-zero, got {input_gain!r}')
        self.a, self.b, self.c = dac_matrices(dt_s)
        self.gain = observer_gain_dual_lqr(self.a, self.c, q_diag, r)
        self.input_gain = float(input_gain)
        x0 = np.asarray(initial_state, dtype=float)
        if x0.shape != (3,) or not np.all(np.isfinite(x0)):
            raise ObserverError(f'initial_state must be 3 finite numbers, got {initial_state!r}')
        self._x = x0.copy()

    @property
    def estimate(self) -> DacEstimate:
        """The current estimate x_hat(k)."""
        return DacEstimate(float(self._x[0]), float(self._x[1]), float(self._x[2]))

    def step(self, *, u: float, y: float) -> DacEstimate:
        """Eq. (30)/(31): advance to k+1 with the input applied over [k, k+1] and y(k)."""
        if not math.isfinite(u) or not math.isfinite(y):
            raise ObserverError(f'observer input u={u!r} and output y={y!r} must be finite')
        innovation = y - float(self._x[0])
        self._x = self.a @ self._x + self.b * (self.input_gain * u) + self.gain * innovation
        return self.estimate


def translational_observer(*, dt_s: float, mass_kg: float, q_diag: Sequence[float],
                           r: float) -> DacObserver:
    """Eq. (30): input ``U_c = F1 + F2`` enters with ``1/m``."""
    if not math.isfinite(mass_kg) or mass_kg <= 0.0:
        raise ObserverError(f'mass_kg must be > 0, got {mass_kg!r}')
    return DacObserver(dt_s=dt_s, input_gain=1.0 / mass_kg, q_diag=q_diag, r=r)


def rotational_observer(*, dt_s: float, inertia_kgm2: float, q_diag: Sequence[float],
                        r: float) -> DacObserver:
    """Eq. (31) with the sign of eq. (17): input ``M_c = b(F1 - F2)`` enters with ``-1/J``."""
    if not math.isfinite(inertia_kgm2) or inertia_kgm2 <= 0.0:
        raise ObserverError(f'inertia_kgm2 must be > 0, got {inertia_kgm2!r}')
    return DacObserver(dt_s=dt_s, input_gain=-1.0 / inertia_kgm2, q_diag=q_diag, r=r)


@dataclass(frozen=True, kw_only=True)
class DetectorConfig:
    """Rough-terrain detection from |z_t1_hat| with hysteresis (the thresholds' split is ours).

    Built from resolved values (``rover_observer.settings.detector_config``); the defaults
    (paper Table V: z_bar_t1 = 0.4) live in ``OBSERVER_SPECS`` only.
    """

    threshold_on_mps2: float   # raise at |z_t1_hat| >= this [m/s^2]
    threshold_off_mps2: float  # release below this (hysteresis band) [m/s^2]
    samples_on: int            # consecutive samples above to raise
    samples_off: int           # consecutive samples below to clear

    def __post_init__(self) -> None:
        for name in ('threshold_on_mps2', 'threshold_off_mps2'):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0.0:
                raise ObserverError(f'{name} must be a finite number > 0, got {v!r}')
        if self.threshold_off_mps2 > self.threshold_on_mps2:
            raise ObserverError('threshold_off_mps2 must be <= threshold_on_mps2 (hysteresis)')
        for name in ('samples_on', 'samples_off'):
            v = getattr(self, name)
            if not isinstance(v, int) or v < 1:
                raise ObserverError(f'{name} must be an integer >= 1, got {v!r}')


class RoughTerrainDetector:
    """Schmitt trigger with dwell counts on |z_t1_hat|: noise cannot make it chatter."""

    def __init__(self, *, config: DetectorConfig) -> None:
        self.config = config
        self.active = False
        self._count = 0
        self.onsets = 0

    def update(self, z_t1_hat: float) -> bool:
        """Feed one estimate; returns the detection flag after this sample."""
        if not math.isfinite(z_t1_hat):
            raise ObserverError(f'z_t1_hat must be finite, got {z_t1_hat!r}')
        mag = abs(z_t1_hat)
        if not self.active:
            self._count = self._count + 1 if mag >= self.config.threshold_on_mps2 else 0
            if self._count >= self.config.samples_on:
                self.active, self._count = True, 0
                self.onsets += 1
        else:
            self._count = self._count + 1 if mag < self.config.threshold_off_mps2 else 0
            if self._count >= self.config.samples_off:
                self.active, self._count = False, 0
        return self.active
