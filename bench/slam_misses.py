"""Where a run's final SLAM position error arises (issue 17): one row per world file.

    python bench/slam_misses.py WORLD.yaml ... [--set node.param=value ...]

Runs each world headless (``rover_bringup.runner.run``) and splits the true final position
error ``e = p_true - p_est`` at the last scan in which a landmark was associated (t_last):

* ``at_last``: the position error at t_last (what the map and the updates left);
* ``heading``: the heading error at t_last carried over the remaining true displacement d,
  ``dpsi J d`` (J the 90-degree rotation): dead reckoning in a heading that is off;
* ``after``: the rest, the odometry noise of the last metres (``e - at_last - heading``).

Each part's share is its component along the final error, ``part . e / |e|^2`` (the three add up
to 1). Also printed: the time and distance driven after t_last, the heading error then, the
map error (RMS landmark error at the end) and the filter's sigma of each part (from P at t_last:
position, and the heading variance times d). Headless (no ROS), deterministic.
"""
from __future__ import annotations

import argparse
import math
import sys
from typing import Any, Sequence

import numpy as np

from rover_bringup.config import default_config_path, resolve_all
from rover_bringup.profiles import overrides_from_args
from rover_bringup.runner import run
from rover_common.scenario import load_scenario
from rover_slam import stepper as slam_stepper


def analyse(path: str, overrides: Any) -> dict[str, float]:
    """Run one world; return the split of its final error (see the module docstring)."""
    values = resolve_all(str(default_config_path('params.yaml')), path, overrides)
    used: list[float] = []  # stamps [s] of the scans with an associated landmark
    holder: dict[str, Any] = {}
    original = slam_stepper.SlamStepper.step

    def step(self: Any, t_ns: int, odometry: Any, observations: Any) -> Any:
        out = original(self, t_ns, odometry, observations)
        holder['slam'] = self.slam
        if self.report is not None and any(a is not None for a in self.report.associations):
            used.append(t_ns / 1e9)
        return out

    slam_stepper.SlamStepper.step = step  # type: ignore[method-assign]
    try:
        rows = run(values, keep_rows=True).rows
    finally:
        slam_stepper.SlamStepper.step = original  # type: ignore[method-assign]
    t = np.array([r['t_s'] for r in rows])
    true = np.array([[r['x_m'], r['y_m'], r['psi_rad']] for r in rows])
    est = np.array([[r['x_est_m'], r['y_est_m'], r['psi_est_rad']] for r in rows])
    k = int(np.searchsorted(t, used[-1] - 1e-9)) if used else 0
    e = true[-1, :2] - est[-1, :2]
    at_last = true[k, :2] - est[k, :2]
    dpsi = math.remainder(true[k, 2] - est[k, 2], math.tau)
    d = true[-1, :2] - true[k, :2]
    heading = dpsi * np.array([-d[1], d[0]])
    after = e - at_last - heading
    e2 = float(e @ e)
    p_pos = rows[k]['p_xx'] + rows[k]['p_yy']
    scen = load_scenario(path)
    slam = holder['slam']
    lm_err = []
    for lx, ly in slam.landmarks:
        lm_err.append(min(math.hypot(lx - a, ly - b) for a, b in scen.landmarks))
    return {
        'final_m': math.sqrt(e2), 'landmarks': len(lm_err),
        'map_rms_m': math.sqrt(sum(v * v for v in lm_err) / len(lm_err)) if lm_err else math.nan,
        't_after_s': float(t[-1] - t[k]), 'd_after_m': float(np.linalg.norm(d)),
        'at_last_m': float(np.linalg.norm(at_last)), 'dpsi_deg': math.degrees(dpsi),
        'heading_m': float(np.linalg.norm(heading)), 'after_m': float(np.linalg.norm(after)),
        'share_at_last': float(at_last @ e) / e2, 'share_heading': float(heading @ e) / e2,
        'share_after': float(after @ e) / e2,
        'sigma_at_last_m': math.sqrt(p_pos),
        'sigma_heading_m': math.sqrt(rows[k]['p_psipsi']) * float(np.linalg.norm(d)),
    }


def main(argv: Sequence[str] | None = None) -> int:
    """Print one markdown row per world and the mean shares."""
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('worlds', nargs='+')
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE')
    args = ap.parse_args(argv)
    overrides = overrides_from_args([], args.set)
    keys = ('final_m', 'landmarks', 'map_rms_m', 't_after_s', 'd_after_m', 'at_last_m',
            'dpsi_deg', 'heading_m', 'after_m', 'share_at_last', 'share_heading', 'share_after',
            'sigma_at_last_m', 'sigma_heading_m')
    print('| world | ' + ' | '.join(keys) + ' |')
    print('|---' * (len(keys) + 1) + '|')
    out = []
    for path in args.worlds:
        r = analyse(path, overrides)
        out.append(r)
        cells = ' | '.join(f'{r[k]:.3f}' if isinstance(r[k], float) else str(r[k]) for k in keys)
        print(f'| {path.rsplit("/", 1)[-1]} | {cells} |', flush=True)
    for k in ('share_at_last', 'share_heading', 'share_after'):
        print(f'mean {k}: {sum(r[k] for r in out) / len(out):+.2f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
