"""The paper's potential fields: eqs. (21)-(28) and the moving repulsive potential (32)-(36).

Pure: no rclpy. Positions in the map frame [m]; the velocity field is in m/s. Steering (21),
repulsive (22, 35) and sigmoid (34) terms, the moving centres of (32)-(33) in the printed and
the origin-free form, and the commands of (25)-(28). docs/design.md says where ours differs.
"""
from __future__ import annotations

import math


def steering_potential(x_m: float, y_m: float, x_d_m: float, y_d_m: float, *, c_s: float,
                       l_s: float) -> float:
    """Eq. (21): ``U_s = C_s sqrt(|X - X_d|^2 + L_s)``."""
    return c_s * math.sqrt((x_m - x_d_m) ** 2 + (y_m - y_d_m) ** 2 + l_s)


def steering_gradient(x_m: float, y_m: float, x_d_m: float, y_d_m: float, *, c_s: float,
                      l_s: float) -> tuple[float, float]:
    """Gradient of eq. (21): ``C_s (X - X_d) / sqrt(|X - X_d|^2 + L_s)``."""
    dx, dy = x_m - x_d_m, y_m - y_d_m
    k = c_s / math.sqrt(dx * dx + dy * dy + l_s)
    return k * dx, k * dy


def repulsive_potential(x_m: float, y_m: float, x_j_m: float, y_j_m: float, *, c_r: float,
                        l_r: float) -> float:
    """Eqs. (22)/(35): ``U_R = C_r exp(-|X - X_j| / L_r)``."""
    return c_r * math.exp(-math.hypot(x_m - x_j_m, y_m - y_j_m) / l_r)


def repulsive_gradient(x_m: float, y_m: float, x_j_m: float, y_j_m: float, *, c_r: float,
                       l_r: float) -> tuple[float, float]:
    """Gradient of eq. (22): ``-(C_r / L_r) exp(-d / L_r) (X - X_j) / d``; zero at the centre."""
    dx, dy = x_m - x_j_m, y_m - y_j_m
    d = math.hypot(dx, dy)
    if d == 0.0:
        return 0.0, 0.0
    k = -c_r / l_r * math.exp(-d / l_r) / d
    return k * dx, k * dy


def sigmoid_gain(z_t1_hat: float, *, gamma: float, z_bar: float) -> float:
    """Eq. (34): ``f = 1 / (1 + exp(-gamma (|z_t1_hat| - z_bar)))`` in (0, 1)."""
    arg = -gamma * (abs(z_t1_hat) - z_bar)
    if arg > 700.0:
        return 1.0 / (1.0 + math.exp(700.0))
    return 1.0 / (1.0 + math.exp(arg))


def moving_centre_paper(x_m: float, y_m: float, psi_rad: float, *, r_m: float,
                        f: float) -> tuple[float, float]:
    """Eqs. (32)-(33) as printed: ``x_i = (x + R cos psi) / f``, ``y_i = (y + R sin psi) / f``."""
    return (x_m + r_m * math.cos(psi_rad)) / f, (y_m + r_m * math.sin(psi_rad)) / f


def moving_centre_origin_free(x_m: float, y_m: float, psi_rad: float, *, r_m: float,
                              f: float) -> tuple[float, float]:
    """Ours: ``X_i = X + (R / f) [cos psi, sin psi]`` ((32)-(33) when the origin is at X)."""
    return x_m + r_m / f * math.cos(psi_rad), y_m + r_m / f * math.sin(psi_rad)


def lookahead_factor(distance_m: float) -> float:
    """Factor ``exp(-1 / |x - x_d|)`` of eqs. (27)-(28); its limit 0 at the goal."""
    if distance_m <= 0.0:
        return 0.0
    return math.exp(-1.0 / distance_m)


def heading_command(v_x: float, v_y: float) -> float:
    """Eq. (26), four-quadrant: ``psi_c = atan2(v_y, v_x)``."""
    return math.atan2(v_y, v_x)


def speed_command(v_x: float, v_y: float) -> float:
    """Eq. (25): ``v_c = sqrt(v_x^2 + v_y^2)``."""
    return math.hypot(v_x, v_y)


def lookahead_offset(v_x: float, v_y: float, factor_x: float, factor_y: float, *,
                     floor_mps: float) -> tuple[float, float]:
    """Position-command offset of eqs. (27)-(28), ``(v_x f_x, v_y f_y)``, floored.

    Raised along the same direction to a length of at least ``floor_mps`` (ours; 0 = as printed).
    """
    ox, oy = v_x * factor_x, v_y * factor_y
    n = math.hypot(ox, oy)
    if floor_mps > 0.0 and n < floor_mps:
        if n > 0.0:
            return ox * floor_mps / n, oy * floor_mps / n
        nv = math.hypot(v_x, v_y)
        if nv > 0.0:
            return v_x * floor_mps / nv, v_y * floor_mps / nv
    return ox, oy
