"""Measure whether avoidance depends on where the map origin is (headless runner, no ROS).

    python bench/origin_dependence.py

Translates the whole paper scenario (start, goal, rough disc, landmarks) by a vector and runs
both forms of the moving potential. The printed form (32)-(33) divides a map position by f,
so its behaviour changes with the translation; the origin-free forms (one point, and the
region of points that is the default) do not (what little
changes comes from the sin^2(0.5 x) ripple of eq. 44, which itself depends on x).
"""
from __future__ import annotations

import sys
import tempfile
from pathlib import Path

import yaml

from rover_bringup.config import default_config_path, resolve_all
from rover_bringup.runner import run

SHIFTS = ((0.0, 0.0), (-1.0, -3.0), (-2.15, -3.19), (10.0, 10.0))


def shifted(doc: dict, dx: float, dy: float) -> dict:
    """Return the scenario document translated by (dx, dy) m."""
    sc = dict(doc['scenario'])
    sc['start'] = [sc['start'][0] + dx, sc['start'][1] + dy, sc['start'][2]]
    sc['goal'] = [sc['goal'][0] + dx, sc['goal'][1] + dy]
    sc['rough_regions'] = [dict(r, x_m=r['x_m'] + dx, y_m=r['y_m'] + dy)
                           for r in sc['rough_regions']]
    sc['landmarks'] = [[a + dx, b + dy] for a, b in sc['landmarks']]
    return {'scenario': sc}


def main() -> int:
    """Run every form for every shift and print one row each."""
    params = default_config_path('params.yaml')
    doc = yaml.safe_load(default_config_path('scenario_paper.yaml').read_text())
    tmp = Path(tempfile.mkdtemp(prefix='rover_origin_'))
    print(f'{"shift [m]":>16s} {"form":>12s} {"goal":>5s} {"t_goal s":>8s} '
          f'{"in rough s":>10s} {"max depth m":>11s}')
    for dx, dy in SHIFTS:
        path = tmp / f'sc_{dx}_{dy}.yaml'
        path.write_text(yaml.safe_dump(shifted(doc, dx, dy)))
        for mode in ('paper', 'origin_free', 'region'):
            s = run(resolve_all(params, path, {'potential_guidance': {'avoidance_mode': mode}}),
                    keep_rows=False).summary
            tg = s['goal_reached_time_s']
            print(f'{str((dx, dy)):>16s} {mode:>12s} {"yes" if s["goal_reached"] else "NO":>5s} '
                  f'{tg if tg is not None else float("nan"):8.1f} {s["time_in_rough_s"]:10.2f} '
                  f'{s["max_depth_in_rough_m"]:11.3f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
