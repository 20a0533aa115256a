"""Iterated EKF update of one range/bearing observation (ours; pure numpy, no ROS).

The EKF linearises eqs. 39-40 once, at the prior ``x^-``. The iterated EKF (IEKF; Bell and
Cathey 1993, a Gauss-Newton method on the maximum a posteriori estimate of that one
observation) re-linearises at each iterate ``x_i`` (``x_0 = x^-``)::

    H_i = dh/dx (x_i),  S_i = H_i P H_i^T + R,  K_i = P H_i^T S_i^-1
    x_i+1 = x^- + K_i (z - h(x_i) - H_i (x^- - x_i))          (bearing terms wrapped)

and after the last iterate takes ``P^+ = P - K S K^T`` with the gain of the last linearisation.
One iteration is the EKF update exactly; at convergence ``x`` minimises
``(x - x^-)^T P^-1 (x - x^-) + (z - h(x))^T R^-1 (z - h(x))``. H is sparse (columns x, y, psi,
x_j, y_j), so each iteration costs O(n) and the covariance downdate O(n^2), as the EKF's.
"""

from __future__ import annotations

import math
from typing import Final

import numpy as np

from rover_common.angles import wrap_angle_slam
from rover_slam.models import (
    LANDMARK_DIM,
    MIN_PREDICTED_RANGE_M,
    POSE_DIM,
    FloatArray,
    apply_correction,
    nis,
    sparse_innovation,
)

# Stop iterating when no linearised component (x, y, psi, x_j, y_j) moves more than this.
CONVERGED_STEP: Final[float] = 1e-12


def iterated_update(
    x: FloatArray,
    P: FloatArray,
    z_r: float,
    z_b: float,
    j: int,
    *,
    r_range_m2: float,
    r_bearing_rad2: float,
    iterations: int,
) -> float | None:
    """Correct ``x`` and ``P`` in place with observation (z_r, z_b) of landmark j (IEKF).

    At most ``iterations`` linearisations (1 = the EKF update, bit for bit); fewer once the
    iterate no longer moves (:data:`CONVERGED_STEP`). Returns the NIS of the prior innovation
    (the EKF's), or None (nothing changed) if the landmark sits on an iterate's position.
    """
    col = POSE_DIM + LANDMARK_DIM * j
    prior = x.copy()
    terms = sparse_innovation(prior, P, z_r, z_b, j, r_range_m2=r_range_m2,
                              r_bearing_rad2=r_bearing_rad2)
    if terms is None:
        return None
    nu, hp, s_inv = terms
    first_nis = nis(nu, s_inv)
    px, py, psi = prior[:POSE_DIM].tolist()
    lx, ly = prior[col : col + LANDMARK_DIM].tolist()
    ix, iy, ipsi, ilx, ily = px, py, psi, lx, ly  # the iterate x_i on H's columns
    for _ in range(iterations - 1):
        i00, i01, i11 = s_inv
        gain_t = np.array(((i00, i01), (i01, i11))) @ hp  # K_i^T (2, dim)
        step = nu @ gain_t
        nx, ny, npsi = px + float(step[0]), py + float(step[1]), psi + float(step[2])
        nlx, nly = lx + float(step[col]), ly + float(step[col + 1])
        moved = max(abs(nx - ix), abs(ny - iy), abs(npsi - ipsi), abs(nlx - ilx), abs(nly - ily))
        if moved <= CONVERGED_STEP:
            break
        ix, iy, ipsi, ilx, ily = nx, ny, npsi, nlx, nly
        dx, dy = ilx - ix, ily - iy
        q = dx * dx + dy * dy
        r = math.sqrt(q)
        if r < MIN_PREDICTED_RANGE_M:
            return None
        terms = sparse_innovation(prior, P, z_r, z_b, j, r_range_m2=r_range_m2,
                                  r_bearing_rad2=r_bearing_rad2, linearize_at=(ix, iy, ilx, ily))
        if terms is None:
            return None
        _, hp, s_inv = terms
        # nu_i = z - h(x_i) - H_i (x^- - x_i), H_i at x_i (models.sparse_innovation's rows)
        a0, a1, b0, b1 = dx / r, dy / r, -dy / q, dx / q
        ex, ey, epsi = px - ix, py - iy, wrap_angle_slam(psi - ipsi)
        elx, ely = lx - ilx, ly - ily
        range_res = z_r - r - (a0 * (elx - ex) + a1 * (ely - ey))
        bearing_res = wrap_angle_slam(z_b - math.atan2(dy, dx) + ipsi) - (
            b0 * (elx - ex) + b1 * (ely - ey) - epsi)
        nu = np.array((range_res, bearing_res))
    x[:] = prior
    apply_correction(x, P, nu, hp, s_inv)
    return first_nis

