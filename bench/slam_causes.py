"""Each known cause of EKF-SLAM error and inconsistency, measured by removing it (issue 17).

    python bench/slam_causes.py [--n 40] [--seed 11] [--worlds long] [--jobs 2] [--only NAME ...]
                                [--scenarios DIR]

Runs the same campaign worlds (world i depends only on the seed and i) once per variant, each
variant removing one cause from the simulated truth or the filter (``--scenarios DIR``: the world
files of DIR instead, e.g. a campaign's misses), and prints per variant:

* the mean squared true final position error and its **share** of ours
  (``1 - MSE(variant) / MSE(ours)``: how much of the error the removed cause makes);
* the p95 final error, the fraction of runs within 0.10 m, the heading error;
* the per-run mean NEES (median, and the runs above 9.35), the calibration (true final position
  inside the 95 % ellipse) and the mean 95 % radius at the end;
* goal claims: reached / uncertain / false claims.

The variants (``--set`` overrides of ``config/params.yaml``):

* ``ours``: the defaults (FEJ-EKF, slip on, odometry noise on);
* ``standard EKF``: ``ekf_slam.linearization=current`` (the paper's linearisation at the current
  estimate; its share is the linearisation inconsistency that FEJ removes, with a minus sign);
* ``no slip``: the simulator's slip ratios 0 (our odometry reads the body speed, so slip only
  changes the path);
* ``no yaw-rate noise``: the true odometry's yaw-rate noise 0, the filter unchanged (the
  heading error that dead reckoning accumulates, in turns and straight alike);
* ``no speed noise``: the true odometry's speed noise 0, the filter unchanged.

Headless (no ROS), deterministic; timing is not measured.
"""
from __future__ import annotations

import argparse
import math
import statistics
import sys
import tempfile
from pathlib import Path
from typing import Any, Mapping, Sequence

from rover_bringup.campaign import build_tasks, execute
from rover_bringup.config import default_config_path, parse_overrides

VARIANTS: dict[str, tuple[str, ...]] = {
    'ours': (),
    'standard EKF': ('ekf_slam.linearization=current',),
    'no slip': ('simulator.slip_nominal=0.0', 'simulator.slip_rough=0.0'),
    'no yaw-rate noise': ('simulator.odom_yaw_rate_std_radps=0.0',),
    'no speed noise': ('simulator.odom_speed_std_mps=0.0',),
}


def _p(values: Sequence[float], q: float) -> float:
    s = sorted(values)
    return s[min(len(s) - 1, max(0, math.ceil(q * len(s)) - 1))] if s else math.nan


def stats(rows: Sequence[Mapping[str, Any]]) -> dict[str, float]:
    """Return the variant's numbers (see the module docstring)."""
    err = [r['slam_final_position_error_m'] for r in rows]
    nees = [r['nees_mean'] for r in rows]
    return {
        'runs': len(rows),
        'mse_m2': statistics.fmean(e * e for e in err),
        'p95_m': _p(err, 0.95),
        'within_010': sum(e <= 0.10 for e in err) / len(rows),
        'heading_rms_deg': math.degrees(math.sqrt(statistics.fmean(
            r['slam_final_heading_error_rad'] ** 2 for r in rows))),
        'nees_median': statistics.median(nees),
        'nees_over_935': sum(v > 9.35 for v in nees),
        'calibration': sum(bool(r['final_inside_ellipse_95']) for r in rows) / len(rows),
        'r95_mean_m': statistics.fmean(r['final_radius95_m'] for r in rows),
        'reached': sum(r['goal_claim'] == 'reached' for r in rows),
        'uncertain': sum(r['goal_claim'] == 'uncertain' for r in rows),
        'false_claims': sum(bool(r['false_claim']) for r in rows),
        'success': sum(bool(r['success']) for r in rows),
    }


def main(argv: Sequence[str] | None = None) -> int:
    """Run every variant on the same worlds and print one row each."""
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--n', type=int, default=40)
    ap.add_argument('--seed', type=int, default=11)
    ap.add_argument('--worlds', default='long')
    ap.add_argument('--jobs', type=int, default=2)
    ap.add_argument('--only', action='append', default=[], choices=sorted(VARIANTS))
    ap.add_argument('--scenarios', default=None, help='run the *.yaml worlds of this directory')
    args = ap.parse_args(argv)
    params = str(default_config_path('params.yaml'))
    names = [v for v in VARIANTS if not args.only or v in args.only or v == 'ours']
    results: dict[str, dict[str, float]] = {}
    with tempfile.TemporaryDirectory() as tmp:
        for name in names:
            overrides = parse_overrides(list(VARIANTS[name]))
            tasks = build_tasks(n=args.n, seed=args.seed, worlds=args.worlds,
                                out=Path(tmp) / name.replace(' ', '_'), scenarios=args.scenarios,
                                params=params, overrides=overrides)
            rows, _ = execute(tasks, jobs=args.jobs)
            results[name] = stats(rows)
            print(f'{name}: done', file=sys.stderr, flush=True)
    base = results['ours']['mse_m2']
    where = args.scenarios or f'{args.n} {args.worlds} worlds, seed {args.seed}'
    print(f'# {where}; share = 1 - MSE / MSE(ours)')
    print('| variant | final err RMS | share of MSE | p95 | <= 0.10 m | heading RMS | '
          'run NEES median | runs NEES > 9.35 | calibration | mean r95 | reached / uncertain '
          '| false claims | success |')
    print('|---|---|---|---|---|---|---|---|---|---|---|---|---|')
    for name, s in results.items():
        share = 1.0 - s['mse_m2'] / base if base > 0 else math.nan
        print(f"| {name} | {math.sqrt(s['mse_m2']):.3f} m | {share:+.0%} | {s['p95_m']:.3f} m | "
              f"{s['within_010']:.1%} | {s['heading_rms_deg']:.2f} deg | "
              f"{s['nees_median']:.2f} | {s['nees_over_935']} | {s['calibration']:.1%} | "
              f"{s['r95_mean_m']:.3f} m | {s['reached']} / {s['uncertain']} | "
              f"{s['false_claims']} | {s['success']}/{s['runs']} |")
    return 0


if __name__ == '__main__':
    sys.exit(main())
