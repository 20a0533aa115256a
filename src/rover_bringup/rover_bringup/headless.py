"""Headless runner command line: one scenario on the steppers, without ROS.

    python -m rover_bringup.headless [--params P] [--scenario S] [--profile NAME]
                                     [--set node.param=value ...]
                                     [--json out.json] [--trajectory out.csv] [--out PREFIX]
                                     [--max-steps N] [--no-progress] [--progress-every S]

The runner itself is ``rover_bringup.runner``; the configuration ``rover_bringup.config``.
Memory stays bounded however long the run: the trajectory rows are written to the CSV as they
come (``PATH.part``, renamed when the run ends; a failed run leaves none) and the summary is
computed from them as they come; no row is held. A run longer than ``--progress-every``
seconds of wall time prints a progress line that often to stderr (``--no-progress``: none).
"""
from __future__ import annotations

import argparse
import json
import signal
import sys
from pathlib import Path
from typing import Sequence

from rover_bringup.config import RunError, default_config_path, resolve_all
from rover_bringup.runner import PROGRESS_EVERY_S, TrajectoryWriter, format_summary, run
from rover_common.params import ParamError
from rover_common.run_end import EXIT_CODES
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
    ap.add_argument('--max-steps', type=int, default=None, metavar='N',
                    help='stop after step N (N + 1 rows) whatever the duration (exit 0; '
                         'otherwise the exit code is the end\'s, as the launcher\'s)')
    ap.add_argument('--progress', action=argparse.BooleanOptionalAction, default=True,
                    help='print a progress line to stderr on long runs (default: on)')
    ap.add_argument('--progress-every', type=float, default=PROGRESS_EVERY_S, metavar='S',
                    help=f'wall time between progress lines [s] (default {PROGRESS_EVERY_S:g})')
    args = ap.parse_args(argv)
    if hasattr(signal, 'SIGPIPE'):
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)  # `| head` ends quietly
    json_path = args.json or (f'{args.out}.summary.json' if args.out else None)
    traj_path = args.trajectory or (f'{args.out}.trajectory.csv' if args.out else None)
    writer = None
    try:
        from rover_bringup.profiles import overrides_from_args
        values = resolve_all(args.params, args.scenario or None,
                             overrides_from_args(args.profile, args.set))
        if traj_path:
            Path(traj_path).parent.mkdir(parents=True, exist_ok=True)
            writer = TrajectoryWriter(traj_path)
        result = run(values, max_steps=args.max_steps, keep_rows=False,
                     progress=args.progress, progress_every_s=args.progress_every,
                     on_row=None if writer is None else writer.write)
        if writer is not None:
            writer.close()
    except (ParamError, ScenarioError, RunError, ValueError, OSError) as exc:
        if writer is not None:
            writer.discard()
        print(f'headless_run: error: {exc}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        if writer is not None:
            writer.discard()
        print('headless_run: interrupted', file=sys.stderr)
        return 130
    print(format_summary(result.summary))
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        Path(json_path).write_text(json.dumps(result.summary, indent=2) + '\n')
        print(f'summary written to {json_path}')
    if traj_path:
        print(f'trajectory written to {traj_path}')
    # the launcher's exit codes (rover_common.run_end.EXIT_CODES): a run that did not reach
    # the goal is never exit 0; a --max-steps stop is what was asked (0)
    code = EXIT_CODES.get(result.end_kind, 0) if result.end_kind else 0
    if code:
        print(f'headless_run: exit {code} ({result.summary.get("end_reason")})', file=sys.stderr)
    return code


if __name__ == '__main__':
    sys.exit(main())
