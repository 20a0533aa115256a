"""EKF-SLAM landmark map management (ours): add, confirm, merge and prune landmarks.

A new landmark is *tentative* until it has been sighted ``confirm_sightings`` times
(creation included); a tentative landmark unseen for more than ``tentative_timeout_scans``
scans is marginalised out; two landmarks whose difference is within ``merge_gate``
(Mahalanobis, joint covariance) are fused into one. Landmarks with external ids are
confirmed at once and never merged or pruned. The state algebra (augment, remove, fuse) is
in functions of ``(x, P)``; :class:`LandmarkBook` keeps the per-landmark counts. The design
is in docs/design.md.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

import numpy as np
from numpy.typing import NDArray

from rover_slam.models import (
    LANDMARK_DIM,
    POSE_DIM,
    EkfSlamError,
    FloatArray,
    apply_correction,
    finite_float,
    inv_sym2,
)


def check_map_management(
    *,
    max_landmarks: object,
    confirm_sightings: object,
    tentative_timeout_scans: object,
    merge_gate: object,
) -> dict[str, object]:
    """Return the map settings of ``EkfSlamConfig`` checked and normalised, by field name."""
    if (
        isinstance(max_landmarks, bool)
        or not isinstance(max_landmarks, (int, np.integer))
        or max_landmarks < 1
    ):
        raise EkfSlamError(f"max_landmarks must be a positive integer, got {max_landmarks!r}")
    out: dict[str, object] = {"max_landmarks": int(max_landmarks)}
    for name, value, minimum in (
        ("confirm_sightings", confirm_sightings, 1),
        ("tentative_timeout_scans", tentative_timeout_scans, 1),
    ):
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, np.integer))
            or value < minimum
        ):
            raise EkfSlamError(f"{name} must be an integer >= {minimum}, got {value!r}")
        out[name] = int(value)
    gate = finite_float("merge_gate", merge_gate)
    if gate < 0.0:
        raise EkfSlamError(f"merge_gate must be >= 0 (0 = never merge), got {gate!r}")
    out["merge_gate"] = gate
    return out


# --------------------------------------------------------------------------- state algebra


def augment(
    x: FloatArray, P: FloatArray, r_obs: FloatArray, z_r: float, z_b: float
) -> tuple[FloatArray, FloatArray]:
    """Append landmark g(pose, z) with full cross-covariance (Gx, Gz Jacobians of g).

    ``l = [x + r cos(psi + b), y + r sin(psi + b)]`` (the inverse of eqs. 39-40),
    ``P_ll = Gx P_rr Gx^T + Gz R_obs Gz^T`` and ``P_l,all = Gx P_r,all``. Returns new arrays.
    """
    dim = x.shape[0]
    px, py, psi = float(x[0]), float(x[1]), float(x[2])
    c, s = math.cos(psi + z_b), math.sin(psi + z_b)
    g_pose = np.array([[1.0, 0.0, -z_r * s], [0.0, 1.0, z_r * c]])
    g_obs = np.array([[c, -z_r * s], [s, z_r * c]])
    p_l_all = g_pose @ P[:POSE_DIM, :]  # (2, dim) = Gx P_r,all
    p_ll = p_l_all[:, :POSE_DIM] @ g_pose.T + g_obs @ r_obs @ g_obs.T
    new_p = np.empty((dim + LANDMARK_DIM, dim + LANDMARK_DIM))
    new_p[:dim, :dim] = P
    new_p[dim:, :dim] = p_l_all
    new_p[:dim, dim:] = p_l_all.T
    new_p[dim:, dim:] = 0.5 * (p_ll + p_ll.T)
    return np.concatenate([x, [px + z_r * c, py + z_r * s]]), new_p


def remove(x: FloatArray, P: FloatArray, j: int) -> tuple[FloatArray, FloatArray]:
    """Marginalise landmark j out of the state: drop its rows and columns (new arrays)."""
    col = POSE_DIM + LANDMARK_DIM * j
    keep = np.r_[0:col, col + LANDMARK_DIM : x.shape[0]]
    return x[keep], P[np.ix_(keep, keep)]


def merge_distances(x: FloatArray, P: FloatArray, j: int) -> list[float]:
    """Return the Mahalanobis d^2 of ``l_i - l_j`` for every landmark i (inf at i = j). O(n).

    ``S_ij = P_ii + P_jj - P_ij - P_ji`` is the joint covariance of the difference, so the
    shared pose error cancels; d^2 ~ chi2(2) if i and j are one landmark. The map is small
    (tens of landmarks), so Python floats beat numpy's per-call overhead; every operation is
    the one the vectorised form did, in the same order (IEEE-exact + - * /), so the result is
    the same to the last bit.
    """
    n = (x.shape[0] - POSE_DIM) // LANDMARK_DIM
    if not 0 <= j < n:
        raise EkfSlamError(f"landmark index {j!r} out of range 0..{n - 1}")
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


def closest_pair(
    x: FloatArray, P: FloatArray, candidates: Iterable[int], gate: float
) -> tuple[int, int] | None:
    """Return the (keep, drop) pair with the smallest merge d^2 <= ``gate``, or None.

    Over every candidate j and its nearest landmark i; ``keep`` is the older (lower) index.
    """
    best: tuple[float, int, int] | None = None
    for j in sorted(candidates):
        d2 = merge_distances(x, P, j)
        i = min(range(len(d2)), key=d2.__getitem__)  # the first smallest, as argmin
        if d2[i] <= gate and (best is None or d2[i] < best[0]):
            best = (d2[i], i, j)
    if best is None:
        return None
    _, i, j = best
    return min(i, j), max(i, j)


def fuse(x: FloatArray, P: FloatArray, keep: int, drop: int) -> tuple[FloatArray, FloatArray]:
    """Fuse landmark ``drop`` into ``keep``; return the new (x, P).

    Condition on l_keep = l_drop (a noise-free EKF update, H = [.. I .. -I ..]), then
    marginalise l_drop out of the state.  O(n^2): one rank-2 downdate (``x`` and ``P`` are
    corrected in place before the removal).
    """
    ck, cd = POSE_DIM + LANDMARK_DIM * keep, POSE_DIM + LANDMARK_DIM * drop
    hp = P[ck : ck + LANDMARK_DIM, :] - P[cd : cd + LANDMARK_DIM, :]  # H P
    s = hp[:, ck : ck + LANDMARK_DIM] - hp[:, cd : cd + LANDMARK_DIM]  # H P H^T
    s_inv = inv_sym2(float(s[0, 0]), 0.5 * float(s[0, 1] + s[1, 0]), float(s[1, 1]))
    nu = x[cd : cd + LANDMARK_DIM] - x[ck : ck + LANDMARK_DIM]  # 0 - H x
    apply_correction(x, P, nu, hp, s_inv)
    return remove(x, 0.5 * (P + P.T), drop)


# --------------------------------------------------------------------------- bookkeeping


class LandmarkBook:
    """Per landmark (internal index): sightings, scan of the last sighting, external id."""

    def __init__(self, *, confirm_sightings: int, tentative_timeout_scans: int) -> None:
        self.confirm_sightings = confirm_sightings
        self.tentative_timeout_scans = tentative_timeout_scans
        self.scan = 0  # update() calls so far
        self.sightings: list[int] = []  # sightings so far, creation included
        self.last_seen: list[int] = []  # scan of the last sighting
        self.index_of_id: dict[int, int] = {}  # external id -> internal index

    def confirmed(self) -> NDArray[np.bool_]:
        """Return the (n,) mask: landmark sighted >= confirm_sightings times."""
        return np.array(self.sightings, dtype=np.int64) >= self.confirm_sightings

    def added(self) -> None:
        """Record a landmark created in this scan (its first sighting)."""
        self.sightings.append(1)
        self.last_seen.append(self.scan)

    def sighted(self, j: int) -> None:
        """Record a sighting of landmark j in this scan."""
        self.sightings[j] += 1
        self.last_seen[j] = self.scan

    def identified(self, j: int, external_id: int) -> None:
        """Record landmark j's external id: a known identity, confirmed at once."""
        self.index_of_id[external_id] = j
        self.sightings[j] = max(1, self.confirm_sightings)

    def fused(self, keep: int, drop: int) -> None:
        """Record that ``drop`` was fused into ``keep`` (and removed)."""
        self.sightings[keep] += self.sightings[drop]
        self.last_seen[keep] = max(self.last_seen[keep], self.last_seen[drop])
        self.removed(drop)

    def removed(self, j: int) -> None:
        """Record that landmark j left the state; re-index the ones after it."""
        del self.sightings[j]
        del self.last_seen[j]
        self.index_of_id = {
            ext: idx - (idx > j) for ext, idx in self.index_of_id.items() if idx != j
        }

    def stale(self) -> list[int]:
        """Return the tentative landmarks not sighted for more than tentative_timeout_scans."""
        with_id = set(self.index_of_id.values())
        return [
            j
            for j in range(len(self.sightings))
            if self.sightings[j] < self.confirm_sightings
            and self.scan - self.last_seen[j] > self.tentative_timeout_scans
            and j not in with_id
        ]
