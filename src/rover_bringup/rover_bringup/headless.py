"""Headless runner command line: one scenario on the steppers, without ROS.

    python -m rover_bringup.headless [--params P] [--scenario S] [--profile NAME]
                                     [--set node.param=value ...]
                                     [--json out.json] [--trajectory out.csv] [--out PREFIX]

The runner itself is ``rover_bringup.runner``; the configuration ``rover_bringup.config``.
"""
from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path
from typing import Sequence

from rover_bringup.config import RunError, default_config_path, resolve_all
from rover_bringup.runner import format_summary, run, write_trajectory
from rover_common.params import ParamError
from rover_common.scenario import ScenarioError


def main(argv: Sequence[str] | None = None) -> int:
    """Run one scenario headless from the command line; return the exit status."""
    ap = argparse.ArgumentParser(prog='headless_run',
                                 description='Run one scenario headless (no ROS).')
    ap.add_argument('--params', default=str(default_config_path('params.yaml')))
    ap.add_argument('--scenario', default=str(default_config_path('scenario_paper.yaml')),
                    help="scenario YAML ('' to use the params file's values)")
    ap.add_argument('--profile', action='append', default=[],
                    help='named parameter profile from config/profiles.yaml (e.g. paper_guidance)')
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE',
                    help='override a parameter, e.g. potential_guidance.avoidance_mode=paper')
    ap.add_argument('--json', help='write the summary as JSON here')
    ap.add_argument('--trajectory', help='write the per-step trajectory as CSV here')
    ap.add_argument('--out', help='prefix: writes PREFIX.summary.json and PREFIX.trajectory.csv')
    ap.add_argument('--progress', action='store_true')
    args = ap.parse_args(argv)
    if hasattr(signal, 'SIGPIPE'):
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `| head` ends quietly
    try:
        from rover_bringup.profiles import overrides_from_args
        values = resolve_all(args.params, args.scenario or None,
                             overrides_from_args(args.profile, args.set))
        result = run(values, progress=args.progress)
    except (ParamError, ScenarioError, RunError, ValueError) as exc:
        print(f'headless_run: error: {exc}', file=sys.stderr)
        return 2
    print(format_summary(result.summary))
    json_path = args.json or (f'{args.out}.summary.json' if args.out else None)
    traj_path = args.trajectory or (f'{args.out}.trajectory.csv' if args.out else None)
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        Path(json_path).write_text(json.dumps(result.summary, indent=2) + '\n')
        print(f'summary written to {json_path}')
    if traj_path:
        Path(traj_path).parent.mkdir(parents=True, exist_ok=True)
        write_trajectory(traj_path, result.rows)
        print(f'trajectory written to {traj_path}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
