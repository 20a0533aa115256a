"""Range/bearing sensor model (paper eqs. 39-40) with noise, range limit and field of view.

Pure core: no rclpy. The sensor sees the world only through the true pose and the
scenario's landmark (obstacle) map.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import NamedTuple, Sequence

import numpy as np

from rover_common.angles import wrap_angle


class SensorError(ValueError):
    """Invalid sensor configuration or input."""


@dataclass(frozen=True, kw_only=True)
class SensorConfig:
    """Range/bearing sensor; only the noise follows the paper (Table III, as NOTES reads it).

    Built from resolved values (``rover_sim.settings.sensor_config``); the defaults live in
    ``SENSOR_SPECS`` only.
    """

    max_range_m: float            # ours
    min_range_m: float            # ours: blind zone (a landmark under the rover)
    field_of_view_rad: float      # ours: full angle, centred on the heading
    range_noise_std_m: float      # paper Table III: variance 0.01^2 m^2
    bearing_noise_std_rad: float  # paper Table III: variance (pi/180)^2

    def __post_init__(self) -> None:
        for name in ('max_range_m', 'field_of_view_rad'):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v <= 0.0:
                raise SensorError(f'{name} must be a finite number > 0, got {v!r}')
        if not math.isfinite(self.min_range_m) or not 0.0 <= self.min_range_m < self.max_range_m:
            raise SensorError('min_range_m must be in [0, max_range_m)')
        if self.field_of_view_rad > 2.0 * math.pi:
            raise SensorError('field_of_view_rad must be <= 2*pi')
        for name in ('range_noise_std_m', 'bearing_noise_std_rad'):
            v = getattr(self, name)
            if not isinstance(v, (int, float)) or not math.isfinite(v) or v < 0.0:
                raise SensorError(f'{name} must be a finite number >= 0, got {v!r}')


class Detection(NamedTuple):
    """One range/bearing measurement in the base_link frame."""

    range_m: float
    bearing_rad: float
    landmark_index: int  # ground-truth index; never given to the estimator


def range_bearing(x_m: float, y_m: float, psi_rad: float,
                  lx_m: float, ly_m: float) -> tuple[float, float]:
    """Eqs. (39)-(40): ``r = sqrt(dx^2 + dy^2)``, ``phi = atan2(dy, dx) - psi`` (wrapped)."""
    dx, dy = lx_m - x_m, ly_m - y_m
    return math.hypot(dx, dy), wrap_angle(math.atan2(dy, dx) - psi_rad)


def validate_landmarks(landmarks_xy: Sequence[Sequence[float]]) -> np.ndarray:
    """Landmark map as an (n, 2) float array; raises SensorError on bad shape/values."""
    try:
        arr = np.asarray(landmarks_xy, dtype=float)
    except (TypeError, ValueError) as exc:
        raise SensorError(f'landmarks must be a list of [x, y] pairs: {exc}') from exc
    if arr.size == 0:
        raise SensorError('landmark map is empty: the sensor needs at least one landmark')
    if arr.ndim != 2 or arr.shape[1] != 2:
        raise SensorError(f'landmarks must be a list of [x, y] pairs, got shape {arr.shape}')
    if not np.all(np.isfinite(arr)):
        raise SensorError('landmark coordinates must be finite')
    return arr


class RangeBearingSensor:
    """Noisy range/bearing sensor over a static landmark map (eq. 43: landmarks are static)."""

    def __init__(self, *, config: SensorConfig, landmarks_xy: Sequence[Sequence[float]]) -> None:
        self.config = config
        self.landmarks = validate_landmarks(landmarks_xy)
        # the same doubles as Python floats: the per-step loops do not convert numpy scalars
        self._landmarks_xy = tuple((float(lx), float(ly)) for lx, ly in self.landmarks)

    def visible(self, x_m: float, y_m: float, psi_rad: float) -> list[int]:
        """Return the landmarks inside the range limit and field of view (noise-free test)."""
        return [j for j, _r, _phi in self._in_view(x_m, y_m, psi_rad)]

    def _in_view(self, x_m: float, y_m: float,
                 psi_rad: float) -> list[tuple[int, float, float]]:
        """(index, r, phi) of each visible landmark, noise-free.

        Eqs. (39)-(40) with :func:`range_bearing`'s operations, inlined (calling it for every
        landmark at every step took ten times as long); the bearing only within range.
        """
        half_fov = 0.5 * self.config.field_of_view_rad
        lo, hi = self.config.min_range_m, self.config.max_range_m
        out = []
        for j, (lx, ly) in enumerate(self._landmarks_xy):
            dx, dy = lx - x_m, ly - y_m
            r = math.hypot(dx, dy)
            if lo <= r <= hi:
                phi = wrap_angle(math.atan2(dy, dx) - psi_rad)
                if abs(phi) <= half_fov:
                    out.append((j, r, phi))
        return out

    def observe(self, x_m: float, y_m: float, psi_rad: float,
                rng: np.random.Generator) -> list[Detection]:
        """Measure every visible landmark: eqs. (39)-(40) plus white Gaussian noise w(k).

        Two normal draws per visible landmark, in landmark order, so a seed fixes the run.
        """
        for name, v in (('x_m', x_m), ('y_m', y_m), ('psi_rad', psi_rad)):
            if not math.isfinite(v):
                raise SensorError(f'pose {name} must be finite, got {v!r}')
        out: list[Detection] = []
        for j, r, phi in self._in_view(x_m, y_m, psi_rad):
            n_r, n_phi = rng.standard_normal(2)
            r_meas = max(0.5 * self.config.min_range_m,
                         r + self.config.range_noise_std_m * float(n_r))
            if r_meas <= 0.0:
                continue
            phi_meas = wrap_angle(phi + self.config.bearing_noise_std_rad * float(n_phi))
            out.append(Detection(r_meas, phi_meas, j))
        return out


def in_dropout(t_s: float, windows: Sequence[Sequence[float]]) -> bool:
    """Tell whether ``t_s`` is inside a landmark dropout window [t_start_s, t_end_s) (ours).

    The sensor sees nothing then and draws no noise (the SLAM coasts on odometry).
    """
    return any(w[0] <= t_s < w[1] for w in windows)
