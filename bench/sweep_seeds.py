"""Closed-loop statistics over seeds for each avoidance form (headless runner, no ROS).

    python bench/sweep_seeds.py [--seeds 20] [--set node.param=value ...]

Prints, per configuration (a list of profiles from config/profiles.yaml), how many seeded runs
of the paper scenario detected the rough region, succeeded by truth, reached the goal by the
estimate, raised false detections, and the mean/max time and depth inside the region.
"""
from __future__ import annotations

import argparse
import statistics
import sys

from rover_bringup.config import default_config_path, parse_overrides, resolve_all
from rover_bringup.runner import run
from rover_bringup.profiles import load_profiles, merge_overrides

CONFIGS = {  # name -> profiles of config/profiles.yaml applied on top of params.yaml
    'ours (default)': (),
    'point hazards (landed main)': ('point_hazards',),
    'paper avoidance (32)-(33)': ('paper_avoidance',),
    'paper (every printed choice)': ('paper',),
}


def main() -> int:
    """Run every configuration over the seeds and print one row of statistics each."""
    ap = argparse.ArgumentParser()
    ap.add_argument('--seeds', type=int, default=20)
    ap.add_argument('--set', action='append', default=[])
    args = ap.parse_args()
    extra = parse_overrides(args.set)
    scenario = default_config_path('scenario_paper.yaml')
    params = default_config_path('params.yaml')
    print(f'{"configuration":32s} {"detected":>8s} {"success":>7s} {"goal":>5s} {"false":>5s} '
          f'{"t_det s":>8s} '
          f'{"in-rough s":>10s} {"max depth m":>11s} {"t_goal s":>8s} {"RMSE m":>7s}')
    profiles = load_profiles()
    for name, names in CONFIGS.items():
        res = []
        for seed in range(1, args.seeds + 1):
            merged = merge_overrides(*(profiles[p] for p in names), extra)
            values = resolve_all(params, None, merged)
            # scenario file gives the geometry; the seed is swept here
            for node in values:
                values[node]['scenario_file'] = str(scenario)
            vals = {n: dict(v) for n, v in values.items()}
            # apply the scenario, then override the seed
            from rover_sim import settings as ss
            vals['simulator'], _ = ss.apply_scenario(vals['simulator'])
            vals['range_bearing_sensor'], _ = ss.apply_scenario(vals['range_bearing_sensor'])
            for n in ('simulator', 'range_bearing_sensor'):
                vals[n]['scenario_file'] = ''
                vals[n]['seed'] = seed
            res.append(run(vals, keep_rows=False).summary)
        det = sum(r['first_detection_time_s'] is not None for r in res)
        goal = sum(r['goal_reached'] for r in res)
        ok = sum(r['success'] for r in res)
        false = sum(r['false_detections_on_normal_ground'] for r in res)
        tdet = [r['first_detection_time_s'] for r in res
                if r['first_detection_time_s'] is not None]
        tin = [r['time_in_rough_s'] for r in res]
        depth = [r['max_depth_in_rough_m'] for r in res]
        tgoal = [r['goal_reached_time_s'] for r in res if r['goal_reached_time_s'] is not None]
        rmse = [r['slam_position_rmse_m'] for r in res]
        print(f'{name:32s} {det:>4d}/{len(res):<3d} {ok:>4d}/{len(res):<2d} '
              f'{goal:>2d}/{len(res):<2d} {false:>5d} '
              f'{statistics.mean(tdet) if tdet else float("nan"):8.2f} '
              f'{statistics.mean(tin):5.2f}/{max(tin):4.1f} '
              f'{statistics.mean(depth):5.3f}/{max(depth):5.3f} '
              f'{statistics.mean(tgoal) if tgoal else float("nan"):8.1f} '
              f'{statistics.mean(rmse):7.4f}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
