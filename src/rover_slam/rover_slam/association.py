"""EKF-SLAM data association (ours; the paper does not say how observations are matched).

Unknown correspondences: Mahalanobis gating, greedy nearest-first, at most one observation
per landmark per scan (``association_gate``, ``new_landmark_gate``); known correspondences:
one external id per observation. The choice of the gates is in docs/design.md.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from rover_common.angles import wrap_angles_slam
from rover_slam.models import (
    LANDMARK_DIM,
    MIN_PREDICTED_RANGE_M,
    POSE_DIM,
    EkfSlamError,
    FloatArray,
    finite_float,
    nis,
    sparse_innovation,
)


def check_gates(association_gate: object, new_landmark_gate: object) -> tuple[float, float]:
    """Return the two gates checked: ``0 < association_gate <= new_landmark_gate``."""
    association = finite_float("association_gate", association_gate)
    new_landmark = finite_float("new_landmark_gate", new_landmark_gate)
    if association <= 0.0:
        raise EkfSlamError(f"association_gate must be > 0, got {association!r}")
    if new_landmark < association:
        raise EkfSlamError(
            f"new_landmark_gate ({new_landmark!r}) must be >= association_gate "
            f"({association!r})"
        )
    return association, new_landmark


def validate_ids(landmark_ids: Sequence[int], num_obs: int) -> list[int]:
    """Return one external landmark id per observation (known correspondences), checked."""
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


def mahalanobis_all(
    x: FloatArray, P: FloatArray, z: FloatArray, *, r_range_m2: float, r_bearing_rad2: float
) -> FloatArray:
    """Squared Mahalanobis distance of every observation to every landmark, (m, n). O(m n).

    Same S = H P H^T + R_obs as the update, written out per landmark: with
    u = l_j - (x, y), C = Cov(u), c = Cov(u, psi), d = (dx, dy), d' = (-dy, dx):
    S_rr = d C d^T / q,  S_rb = d C d'^T / (r q) - d.c / r,
    S_bb = d' C d'^T / q^2 - 2 d'.c / q + P_psipsi, plus R_obs (``r_range_m2``,
    ``r_bearing_rad2``) on the diagonal.
    """
    n = (x.shape[0] - POSE_DIM) // LANDMARK_DIM
    px, py, psi = x[:POSE_DIM].tolist()
    lm = x[POSE_DIM:].reshape(n, LANDMARK_DIM)
    dx, dy = lm[:, 0] - px, lm[:, 1] - py
    q = dx * dx + dy * dy
    observable = q > MIN_PREDICTED_RANGE_M**2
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
    s_rr = dcd / q + r_range_m2
    s_rb = dcp / (r * q) - (dx * c_x + dy * c_y) / r
    s_bb = pcp / (q * q) - 2.0 * (dx * c_y - dy * c_x) / q + p22 + r_bearing_rad2
    det = s_rr * s_bb - s_rb * s_rb
    nu_r = z[:, 0:1] - r
    nu_b = wrap_angles_slam(z[:, 1:2] - (np.arctan2(dy, dx) - psi))
    d2 = (nu_r * nu_r * s_bb - 2.0 * nu_r * nu_b * s_rb + nu_b * nu_b * s_rr) / det
    d2[:, ~observable] = np.inf
    result: FloatArray = d2
    return result


def mahalanobis_sq(
    x: FloatArray,
    P: FloatArray,
    z_r: float,
    z_b: float,
    j: int,
    *,
    r_range_m2: float,
    r_bearing_rad2: float,
    linearize_at: tuple[float, float, float, float] | None = None,
) -> float | None:
    """Return the d^2 (NIS) of observation (z_r, z_b) to landmark j; None if unobservable.

    ``linearize_at``: where H is evaluated (``models.sparse_innovation``; None: the estimate).
    """
    terms = sparse_innovation(
        x, P, z_r, z_b, j, r_range_m2=r_range_m2, r_bearing_rad2=r_bearing_rad2,
        linearize_at=linearize_at,
    )
    return None if terms is None else nis(terms[0], terms[2])


def associate(
    x: FloatArray,
    P: FloatArray,
    z: FloatArray,
    *,
    r_range_m2: float,
    r_bearing_rad2: float,
    association_gate: float,
    new_landmark_gate: float,
) -> tuple[dict[int, int], list[int], int]:
    """Unknown correspondences: gate, greedy nearest-first, one observation per landmark.

    Returns (observation -> landmark matches, new-landmark candidates, rejected count).
    """
    num_obs = z.shape[0]
    if x.shape[0] == POSE_DIM:
        return {}, list(range(num_obs)), 0
    d2 = mahalanobis_all(x, P, z, r_range_m2=r_range_m2, r_bearing_rad2=r_bearing_rad2)
    obs_idx, lm_idx = np.nonzero(d2 <= association_gate)
    matches: dict[int, int] = {}
    taken: set[int] = set()
    for k in np.argsort(d2[obs_idx, lm_idx], kind="stable").tolist():
        i, j = int(obs_idx[k]), int(lm_idx[k])
        if i not in matches and j not in taken:
            matches[i] = j
            taken.add(j)
    new_candidates: list[int] = []
    rejected = 0
    for i, min_d2 in enumerate(d2.min(axis=1).tolist()):
        if i in matches:
            continue
        if min_d2 > new_landmark_gate:
            new_candidates.append(i)
        else:  # between the gates, or its landmark was taken by a nearer observation
            rejected += 1
    return matches, new_candidates, rejected
