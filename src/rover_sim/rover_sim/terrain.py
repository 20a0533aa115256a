"""Running-resistance field of the simulated terrain (paper eqs. 3-6, 44-45).

Pure core: no rclpy. Units are SI throughout (N, m, kg, m/s^2).

The nominal resistance ``R_x0`` is the Bekker-type sum of eqs. (3)-(6); the simulated
terrain multiplies it by the ripple and rough-disc factor of eq. (44). Several rough
regions are allowed: their sigmoid terms add.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Sequence


class TerrainError(ValueError):
    """Invalid terrain or soil parameters."""


def _require_finite(name: str, value: float) -> None:
    if not isinstance(value, (int, float)) or not math.isfinite(value):
        raise TerrainError(f'{name} must be a finite number, got {value!r}')


def _require_positive(name: str, value: float) -> None:
    _require_finite(name, value)
    if value <= 0.0:
        raise TerrainError(f'{name} must be > 0, got {value!r}')


def _require_non_negative(name: str, value: float) -> None:
    _require_finite(name, value)
    if value < 0.0:
        raise TerrainError(f'{name} must be >= 0, got {value!r}')


@dataclass(frozen=True, kw_only=True)
class SoilParameters:
    """Soil and planet constants of eqs. (4)-(6). None of them is given by the paper.

    Built from resolved values (``rover_sim.settings.soil_parameters``); the defaults (ours:
    lunar gravity and regolith) live in ``SIM_SPECS`` only.
    """

    gravity_mps2: float         # g [m/s^2]
    friction_coeff_mu_x: float  # friction coefficient of eq. (4)
    exponent_n: float           # soil deformation exponent n of eq. (5)
    cohesion_k_c: float         # k_c [N/m^(n+1)] (Bekker)
    friction_k_phi: float       # k_phi [N/m^(n+2)] (Bekker)
    track_width_b_w_m: float    # track (belt) width b_w [m]
    bulldozing_u: float         # coefficient u of eq. (6) [-]
    bulldozing_q_a_n: float     # bulldozing resistance Q_a [N]

    def __post_init__(self) -> None:
        _require_positive('gravity_mps2', self.gravity_mps2)
        _require_non_negative('friction_coeff_mu_x', self.friction_coeff_mu_x)
        _require_positive('exponent_n', self.exponent_n)
        _require_non_negative('cohesion_k_c', self.cohesion_k_c)
        _require_non_negative('friction_k_phi', self.friction_k_phi)
        _require_positive('track_width_b_w_m', self.track_width_b_w_m)
        _require_non_negative('bulldozing_u', self.bulldozing_u)
        _require_non_negative('bulldozing_q_a_n', self.bulldozing_q_a_n)
        if self.cohesion_k_c + self.track_width_b_w_m * self.friction_k_phi <= 0.0:
            raise TerrainError('k_c + b_w*k_phi must be > 0 (eq. 5 divides by it)')


def friction_resistance(*, mu_x: float, mass_kg: float, gravity_mps2: float) -> float:
    """Friction resistance, eq. (4): ``R_fx = mu_x * m * g / 2`` [N]."""
    return 0.5 * mu_x * mass_kg * gravity_mps2


def compaction_resistance(*, mass_kg: float, gravity_mps2: float, half_length_l_m: float,
                          exponent_n: float, k_c: float, k_phi: float, b_w_m: float) -> float:
    """Compaction (compressive) resistance, eq. (5) [N].

    ``R_cx = (m g / (2 l))^((n+1)/n) / ((n+1) (k_c + b_w k_phi)^(1/n))``
    """
    n = exponent_n
    load_per_length = mass_kg * gravity_mps2 / (2.0 * half_length_l_m)
    r_cx: float = (load_per_length ** ((n + 1.0) / n)
                   / ((n + 1.0) * (k_c + b_w_m * k_phi) ** (1.0 / n)))
    return r_cx


def bulldozing_resistance(*, u: float, q_a_n: float) -> float:
    """Bulldozing (excavation) resistance, eq. (6): ``R_h = u * Q_a`` [N]."""
    return u * q_a_n


def nominal_resistance(*, mass_kg: float, half_length_l_m: float, soil: SoilParameters) -> float:
    """Nominal running resistance ``R_x0 = R_fx + R_cx + R_h``, eq. (3) [N]."""
    _require_positive('mass_kg', mass_kg)
    _require_positive('half_length_l_m', half_length_l_m)
    return (friction_resistance(mu_x=soil.friction_coeff_mu_x, mass_kg=mass_kg,
                                gravity_mps2=soil.gravity_mps2)
            + compaction_resistance(mass_kg=mass_kg, gravity_mps2=soil.gravity_mps2,
                                    half_length_l_m=half_length_l_m,
                                    exponent_n=soil.exponent_n, k_c=soil.cohesion_k_c,
                                    k_phi=soil.friction_k_phi, b_w_m=soil.track_width_b_w_m)
            + bulldozing_resistance(u=soil.bulldozing_u, q_a_n=soil.bulldozing_q_a_n))


@dataclass(frozen=True, kw_only=True)
class RoughRegion:
    """One rough (high-resistance) disc of eq. (44)-(45).

    The paper's disc (radius 0.5 m as NOTES reads "sqrt(rho - 0.5)", C_c = 1.5, L_c = 40 /m
    of Table II) is the default of the ``rough_regions`` parameter (``SIM_SPECS``).
    """

    x_m: float
    y_m: float
    radius_m: float
    strength_c_c: float
    sharpness_l_c: float  # [1/m]

    def __post_init__(self) -> None:
        _require_finite('rough region x_m', self.x_m)
        _require_finite('rough region y_m', self.y_m)
        _require_positive('rough region radius_m', self.radius_m)
        _require_non_negative('rough region strength_c_c', self.strength_c_c)
        _require_positive('rough region sharpness_l_c', self.sharpness_l_c)


def _logistic_edge(z: float) -> float:
    """``1 / (1 + exp(z))`` without overflow."""
    if z >= 0.0:
        e = math.exp(-z)
        return e / (1.0 + e)
    return 1.0 / (1.0 + math.exp(z))


def rough_indicator(x_m: float, y_m: float, region: RoughRegion) -> float:
    """Sigmoid disc membership of eq. (44): ``1 / (1 + exp(L_c (rho - r)))`` in [0, 1].

    ``rho`` is eq. (45), the distance from the region's centre.
    """
    rho = math.hypot(x_m - region.x_m, y_m - region.y_m)
    return _logistic_edge(region.sharpness_l_c * (rho - region.radius_m))


def ripple_factor(x_m: float) -> float:
    """Normal-ground ripple of eq. (44): ``sin^2(0.5 x) / 2`` (in [0, 0.5])."""
    s = math.sin(0.5 * x_m)
    return 0.5 * s * s


class ResistanceField:
    """Running resistance ``R_x(x, y)`` of eq. (44) with any number of rough regions."""

    def __init__(self, *, nominal_resistance_n: float, regions: Sequence[RoughRegion]) -> None:
        _require_positive('nominal_resistance_n', nominal_resistance_n)
        for region in regions:
            if not isinstance(region, RoughRegion):
                raise TerrainError(f'regions must be RoughRegion, got {type(region).__name__}')
        self.nominal_resistance_n = float(nominal_resistance_n)
        self.regions: tuple[RoughRegion, ...] = tuple(regions)

    def roughness(self, x_m: float, y_m: float) -> float:
        """Sum of the regions' disc memberships at (x, y) (0 on normal ground)."""
        return sum(rough_indicator(x_m, y_m, r) for r in self.regions)

    def factor(self, x_m: float, y_m: float) -> float:
        """Bracket of eq. (44).

        ``1 + sin^2(0.5x)/2 + sum_j C_c,j / (1 + exp(L_c,j (rho_j - r_j)))``.
        """
        total = 1.0 + ripple_factor(x_m)
        for r in self.regions:
            total += r.strength_c_c * rough_indicator(x_m, y_m, r)
        return total

    def resistance(self, x_m: float, y_m: float) -> float:
        """``R_x(x, y)`` of eq. (44) [N]."""
        return self.factor(x_m, y_m) * self.nominal_resistance_n

    def gradient(self, x_m: float, y_m: float) -> tuple[float, float]:
        """Analytic gradient ``(dR_x/dx, dR_x/dy)`` of eq. (44) [N/m]."""
        gx = 0.25 * math.sin(x_m)  # d/dx [sin^2(0.5x)/2] = sin(0.5x)cos(0.5x)/2 = sin(x)/4
        gy = 0.0
        for r in self.regions:
            dx, dy = x_m - r.x_m, y_m - r.y_m
            rho = math.hypot(dx, dy)
            if rho == 0.0:
                continue
            s = rough_indicator(x_m, y_m, r)
            # d/drho [1/(1+exp(L(rho-r)))] = -L s (1 - s)
            d_rho = -r.strength_c_c * r.sharpness_l_c * s * (1.0 - s)
            gx += d_rho * dx / rho
            gy += d_rho * dy / rho
        return gx * self.nominal_resistance_n, gy * self.nominal_resistance_n
