"""Benchmark of the goal claim's stop radius (not a test): quadratures and time per step.

    python bench/bench_goal_claim.py [--cases 300] [--seed 0] [--repeat 3]

Near the goal the claim (``rover_guidance.goal_claim``) bisects for the largest stop radius at
which it holds, each decision the worse of two offsets (along either axis of the ellipse). On
random covariances for which it bisects, this prints the quadratures and the wall time per
call of :meth:`GoalClaim._stop_radius` against the way it was computed before (the principal
axes decomposed again in each :func:`probability_within_m`, both offsets always integrated),
with their ratios, and checks both give the same stop radius to the last bit.
"""
from __future__ import annotations

import argparse
import math
import random
import time
from typing import Callable

from rover_guidance import goal_claim as gc

CONFIG = dict(goal_x_m=0.0, goal_y_m=0.0, goal_stop_radius_m=0.15, min_stop_radius_m=0.05,
              claim_radius_m=0.35, relocalise_attempts=1, relocalise_range_m=1.0,
              relocalise_timeout_s=60.0, dt_s=0.09, confidence=0.99, stop_sigma_scale=1.0)


def before(claim: gc.GoalClaim, cov: tuple[float, float, float]) -> float:
    """Return the stop radius as computed before: min of both offsets, axes per quadrature."""
    cfg = claim.config
    r = cfg.claim_radius_m

    def ok(d: float) -> bool:
        theta = 0.5 * math.atan2(2.0 * cov[1], cov[0] - cov[2])
        c, s = math.cos(theta), math.sin(theta)
        return min(gc.probability_within_m(d * c, d * s, *cov, r),
                   gc.probability_within_m(-d * s, d * c, *cov, r)) >= cfg.confidence
    lo_r, hi_r = cfg.min_stop_radius_m, cfg.goal_stop_radius_m
    if ok(hi_r) or not ok(lo_r):
        return hi_r
    for _ in range(20):
        mid = 0.5 * (lo_r + hi_r)
        lo_r, hi_r = (mid, hi_r) if ok(mid) else (lo_r, mid)
    return lo_r


def after(claim: gc.GoalClaim, cov: tuple[float, float, float]) -> float:
    """Return the stop radius as the claim computes it (axes once, the failing offset first)."""
    return claim._stop_radius(gc.radius95_m(*cov), cov, gc.principal_axes(*cov))


def bisecting_cases(n: int, seed: int) -> list[tuple[float, float, float]]:
    """Return ``n`` random covariances at which the stop radius lies strictly inside."""
    rng = random.Random(seed)
    claim = gc.GoalClaim(gc.ClaimConfig(**CONFIG))
    out: list[tuple[float, float, float]] = []
    while len(out) < n:
        s1 = rng.uniform(0.02, 0.2)
        s2 = s1 * rng.uniform(0.05, 1.0)
        th = rng.uniform(-math.pi, math.pi)
        c, s = math.cos(th), math.sin(th)
        cov = (c * c * s1 * s1 + s * s * s2 * s2, c * s * (s1 * s1 - s2 * s2),
               s * s * s1 * s1 + c * c * s2 * s2)
        if 0.05 < after(claim, cov) < 0.15:
            out.append(cov)
    return out


Cov = tuple[float, float, float]


def measure(fn: Callable[[gc.GoalClaim, Cov], float], cases: list[Cov],
            repeat: int) -> tuple[list[float], float, float]:
    """Return the stop radii, quadratures per call and the best wall time per call [s]."""
    claim = gc.GoalClaim(gc.ClaimConfig(**CONFIG))
    count = [0]
    inner = gc._disc_mass

    def counted(*args: object) -> float:
        count[0] += 1
        return inner(*args)  # type: ignore[arg-type]
    gc._disc_mass = counted   # type: ignore[assignment]
    try:
        radii = [fn(claim, cov) for cov in cases]
    finally:
        gc._disc_mass = inner
    best = math.inf
    for _ in range(repeat):
        t0 = time.perf_counter()
        for cov in cases:
            fn(claim, cov)
        best = min(best, time.perf_counter() - t0)
    return radii, count[0] / len(cases), best / len(cases)


def main() -> int:
    """Run the bench; print its table."""
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--cases', type=int, default=300)
    ap.add_argument('--seed', type=int, default=0)
    ap.add_argument('--repeat', type=int, default=3)
    args = ap.parse_args()
    cases = bisecting_cases(args.cases, args.seed)
    r0, q0, t0 = measure(before, cases, args.repeat)
    r1, q1, t1 = measure(after, cases, args.repeat)
    same = all(a.hex() == b.hex() for a, b in zip(r0, r1))
    print(f'{len(cases)} covariances at which the stop radius bisects (seed {args.seed})')
    print('| | quadratures per call | time per call |\n|---|---|---|')
    print(f'| before | {q0:.1f} | {1e3 * t0:.2f} ms |')
    print(f'| now | {q1:.1f} | {1e3 * t1:.2f} ms |')
    print(f'| ratio before / now | {q0 / q1:.2f} | {t0 / t1:.2f} |')
    print('stop radii identical to the last bit:', 'yes' if same else 'NO')
    return 0 if same else 1


if __name__ == '__main__':
    raise SystemExit(main())
