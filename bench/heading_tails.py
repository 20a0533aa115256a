"""How far in the tail of the modelled noise a run's heading error lies (issue 17).

    python bench/heading_tails.py WORLD.yaml ... [--set node.param=value ...] [--streams N]

Runs each world headless (``rover_bringup.runner.run``) and prints one row per world:

* the final true position error and the final 95 % radius, and the goal claim;
* the heading error z = (psi_true - psi_est) / sigma_psi at its largest |z| over the run (and
  when): how many of the filter's own sigmas the heading is off;
* the odometry's yaw-rate noise as drawn (measured minus true yaw rate, per step): its largest
  standardised partial sum ``max_k |S_k| / sqrt(k)`` (k >= 20) and at which step, the tail the
  dead reckoning integrates; with ``--streams N``, the fraction of N fresh odometry streams
  (scenario seeds 1000...) of the same length whose largest partial sum reaches it.

A consistent filter whose model matches the simulated noise makes |z| > 4 rare; when the noise
itself is that far in its tail, the error is the model's, not a bug. Headless (no ROS).
"""
from __future__ import annotations

import argparse
import math
import sys
from typing import Any, Sequence

import numpy as np

from rover_bringup.config import default_config_path, parse_overrides, resolve_all
from rover_bringup.metrics import radius95_m
from rover_bringup.runner import run
from rover_sim import stepper as sim_stepper
from rover_sim.settings import ODOMETRY_STREAM, rng_stream

MIN_K = 20   # partial sums of fewer steps are left out (their sqrt(k) scaling is noisy)


def largest_partial_sum(noise: np.ndarray) -> tuple[float, int]:
    """``max_k |S_k| / sqrt(k)`` over k >= MIN_K of the standardised noise, and its k."""
    if noise.size < MIN_K:
        raise SystemExit(f'a run of {noise.size} steps is too short (at least {MIN_K})')
    k = np.arange(1, noise.size + 1)
    z = np.abs(np.cumsum(noise)) / np.sqrt(k)
    j = int(np.argmax(z[MIN_K - 1:])) + MIN_K - 1
    return float(z[j]), j + 1


def stream_tail(z: float, steps: int, streams: int) -> str:
    """How many of ``streams`` fresh odometry streams have a largest partial sum >= z."""
    hits = 0
    for seed in range(1000, 1000 + streams):
        draws = rng_stream(seed, ODOMETRY_STREAM).standard_normal((steps, 2))[:, 1]
        hits += largest_partial_sum(draws)[0] >= z
    return f'{hits}/{streams}'


def analyse(path: str, overrides: Any, streams: int) -> dict[str, Any]:
    """Run one world; return its row (see the module docstring)."""
    values = resolve_all(str(default_config_path('params.yaml')), path, overrides)
    yaw_noise: list[float] = []   # measured minus true yaw rate, once per step [rad/s]
    original = sim_stepper.SimulatorStepper.outputs
    seen: set[int] = set()

    def outputs(self: Any) -> Any:
        out = original(self)
        if out.t_ns not in seen:
            seen.add(out.t_ns)
            yaw_noise.append(out.odometry.yaw_rate_radps - self.state.omega_radps)
        return out

    sim_stepper.SimulatorStepper.outputs = outputs  # type: ignore[method-assign]
    try:
        result = run(values, keep_rows=True)
    finally:
        sim_stepper.SimulatorStepper.outputs = original  # type: ignore[method-assign]
    rows, summary = result.rows, result.summary
    zs = [(math.remainder(r['psi_rad'] - r['psi_est_rad'], math.tau) / math.sqrt(r['p_psipsi']),
           r['t_s']) for r in rows if r['p_psipsi'] > 0.0]
    heading_z, heading_t = max(zs, key=lambda zt: abs(zt[0]))
    std = float(values['simulator']['odom_yaw_rate_std_radps'])
    if not std > 0.0:
        raise SystemExit(f'{path}: the odometry has no yaw-rate noise (std {std})')
    noise = np.array(yaw_noise) / std
    z_sum, k = largest_partial_sum(noise)
    last = rows[-1]
    return {
        'world': path.rsplit('/', 1)[-1],
        'final_err_m': math.hypot(last['x_m'] - last['x_est_m'], last['y_m'] - last['y_est_m']),
        'r95_m': radius95_m(last['p_xx'], last['p_xy'], last['p_yy']),
        'claim': summary.get('goal_claim'),
        'true_dist_m': summary.get('final_true_distance_to_goal_m'),
        'heading_z': heading_z, 'heading_z_t_s': heading_t,
        'noise_sum_z': z_sum, 'noise_sum_k': k,
        'streams_reaching': stream_tail(z_sum, noise.size, streams) if streams else None,
    }


def main(argv: Sequence[str] | None = None) -> int:
    """Print one row per world file."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('worlds', nargs='+')
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE')
    ap.add_argument('--streams', type=int, default=0)
    args = ap.parse_args(argv)
    overrides = parse_overrides(args.set) if args.set else None
    cols = ['world', 'final_err_m', 'r95_m', 'claim', 'true_dist_m', 'heading_z',
            'heading_z_t_s', 'noise_sum_z', 'noise_sum_k', 'streams_reaching']
    print('| ' + ' | '.join(cols) + ' |')
    print('|' + '---|' * len(cols))
    for path in args.worlds:
        row = analyse(path, overrides, args.streams)
        cells = [f'{row[c]:.3f}' if isinstance(row[c], float) else str(row[c]) for c in cols]
        print('| ' + ' | '.join(cells) + ' |')
    return 0


if __name__ == '__main__':
    sys.exit(main())
