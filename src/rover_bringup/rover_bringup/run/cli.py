"""Launcher: the whole rover graph in one process (one executor) or as one process per node.

    python -m rover_bringup.launcher [--processes one|many] [--clock lockstep|realtime]
        [--params P] [--scenario S] [--set node.param=value ...] [--record bags/run.mcap|DIR]
        [--foxglove [PORT]] [--json out.json] [--trajectory out.csv] [--wall-timeout 900]
        [--namespace /rover1 | --rover /rover1=scenario_a.yaml --rover /rover2=scenario_b.yaml]

Namespaces: every node uses relative topic names, so ``--namespace /rover1`` moves the whole
rover -- nodes, topics, start barrier and its clock (/rover1/clock; use_sim_time follows it
through ``-r /clock:=clock``). ``--rover NS=SCENARIO`` (repeatable) runs several rovers at
once on one domain, each a run of its own (monitor, recorder, summary, JSON), its output
paths suffixed with the namespace (bags/run.mcap -> bags/run_rover1.mcap); the exit code is
the largest of theirs.

The launcher adds a monitor node that matches every step's messages by exact stamp into the
same trajectory rows the headless runner produces, prints progress, and ends the run on
goal (plus the same 2 s settle as the headless runner), on the scenario's duration, on the
wall timeout, or on Ctrl-C. Child processes get SIGINT, then SIGTERM, then SIGKILL, a few
seconds apart; none is left behind. The summary (and JSON) is the headless runner's.

Supervision: a child that dies ends the run at once (named, with its exit code or signal);
a step that does not complete within ``--stall-timeout`` seconds of wall time ends it too
(the missing topics are named). Children die with the launcher even when it is SIGKILLed
(``PR_SET_PDEATHSIG``, rover_common.ros.die_with_parent). Step 0 waits for the start
barrier: every node, the monitor and the recorder matched on all their topics.

One run, one graph: the launcher runs on a ROS domain of its own (rover_bringup.domain):
``--domain N``, else the ``ROS_DOMAIN_ID`` the environment sets, else a free one it claims
(with localhost-only discovery unless ``ROS_AUTOMATIC_DISCOVERY_RANGE`` is set); the domain
is printed and recorded in the summary (``graph.ros_domain``). Every node and the monitor
also watch the graph's topics for foreign publishers (rover_common.intruders).

Exit codes (rover_common.run_end.EXIT_CODES): 0 goal reached, 1 duration reached without
the goal, 2 bad configuration or usage, 3 a node died, 4 the graph stalled, 5 wall timeout,
6 a foreign publisher on the graph's topics (lockstep; in real time, one on a topic that
``foreign_publishers: refuse`` kept a step from completing), 7 the recording failed (a write
error: full disk, I/O error; the bag is cut back to its last complete record), 8 no progress
(``simulator.no_progress_s``), 9 goal reached but uncertain, 130 interrupted by SIGINT
(Ctrl-C), 143 interrupted by SIGTERM.

This module is the command line only: the run is :mod:`rover_bringup.run.graph_run`.
"""
from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import sys
from pathlib import Path
from typing import Any, Sequence

from rover_bringup.config import RunError, default_config_path
from rover_bag.recorder import RecorderError
from rover_bag.writer import WriterError
from rover_bringup.dds import use_fast_discovery
from rover_bringup.domain import DomainError, claim_domain
from rover_bringup.profiles import overrides_from_args
from rover_bringup.run.graph_run import launch_rovers
from rover_bringup.run.plan import STALL_TIMEOUT_S, LaunchConfig
from rover_bringup.runner import format_summary, write_trajectory
from rover_common.params import ParamError
from rover_common.names import normalize_namespace
from rover_common.scenario import ScenarioError

PROG = 'launch_graph'


def parser() -> argparse.ArgumentParser:
    """Return the launcher's argument parser."""
    ap = argparse.ArgumentParser(prog=PROG, description=__doc__.split('\n\n')[0])
    ap.add_argument('--params', default=str(default_config_path('params.yaml')))
    ap.add_argument('--scenario', default=str(default_config_path('scenario_paper.yaml')))
    ap.add_argument('--processes', choices=('one', 'many'), default='one')
    ap.add_argument('--clock', choices=('lockstep', 'realtime'), default='lockstep')
    ap.add_argument('--profile', action='append', default=[],
                    help='named parameter profile from config/profiles.yaml (e.g. paper_guidance)')
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE')
    ap.add_argument('--record', help='record every topic: x.mcap (one file) or DIR (a rosbag2 '
                    'bag directory)')
    ap.add_argument('--foxglove', nargs='?', const=8765, type=int, metavar='PORT',
                    help='serve every topic over the Foxglove WebSocket protocol (default port '
                         '8765)')
    ap.add_argument('--json', help='write the summary as JSON here')
    ap.add_argument('--trajectory', help='write the per-step trajectory as CSV here')
    ap.add_argument('--wall-timeout', type=float, default=900.0,
                    help='wall-clock limit of the run [s]')
    ap.add_argument('--stall-timeout', type=float, default=STALL_TIMEOUT_S,
                    help='wall time a step may take before the run ends as stalled [s] '
                         '(default %(default)s)')
    ap.add_argument('--wait-for', action='append', default=[], metavar='NODE',
                    help='step 0 also waits until this node announces that its subscriptions are '
                         'matched (rover_common.ros.ReadyAnnouncer; e.g. a recorder_node)')
    ap.add_argument('--namespace', default='/', metavar='NS',
                    help="the rover's ROS namespace (default '/'): nodes, topics and its clock "
                         "move to NS (e.g. /rover1/slam/pose, /rover1/clock)")
    ap.add_argument('--rover', action='append', default=[], metavar='NS=SCENARIO',
                    help='run one rover per --rover at once on this domain, in namespace NS on '
                         'SCENARIO; --record/--json/--trajectory get a _NS suffix per rover')
    ap.add_argument('--executor', choices=('events', 'single'), default='events')
    ap.add_argument('--domain', type=int, metavar='N',
                    help='ROS domain id of the run (default: ROS_DOMAIN_ID if set, else a '
                         'free one is claimed and printed)')
    ap.add_argument('--quiet', action='store_true')
    return ap


def per_rover_path(path: str | None, namespace: str) -> str | None:
    """Return an output path with the rover's namespace in it.

    'bags/run.mcap' -> 'bags/run_rover1.mcap', 'bags/run' -> 'bags/run_rover1' (a bag
    directory), 'out.json' -> 'out_rover1.json' for the rover in '/rover1'.
    """
    if not path:
        return path
    tag = normalize_namespace(namespace).strip('/').replace('/', '_') or 'root'
    p = Path(path)
    return str(p.with_name(f'{p.stem}_{tag}{p.suffix}')) if p.suffix else f'{path}_{tag}'


def parse_rover(text: str) -> tuple[str, str]:
    """'/rover1=scenario.yaml' -> ('/rover1', 'scenario.yaml')."""
    ns, sep, scenario = text.partition('=')
    if not sep or not ns.strip() or not scenario.strip():
        raise RunError(f'--rover wants NAMESPACE=SCENARIO, got {text!r}')
    return normalize_namespace(ns), scenario.strip()


def configs(args: argparse.Namespace) -> list[LaunchConfig]:
    """Return the run of each rover the arguments ask for (one without --rover)."""
    cfg = LaunchConfig(params=args.params, scenario=args.scenario or None,
                       processes=args.processes, clock=args.clock,
                       overrides=overrides_from_args(args.profile, args.set),
                       record=args.record,
                       wall_timeout_s=args.wall_timeout, quiet=args.quiet,
                       executor=args.executor, stall_timeout_s=args.stall_timeout,
                       foxglove_port=args.foxglove, wait_for=tuple(args.wait_for),
                       namespace=normalize_namespace(args.namespace))
    if not args.rover:
        return [cfg]
    if args.namespace != '/':
        raise RunError('give --namespace or --rover NS=SCENARIO, not both')
    cfgs = []
    for i, text in enumerate(args.rover):
        ns, scenario = parse_rover(text)
        cfgs.append(dataclasses.replace(
            cfg, namespace=ns, scenario=scenario, record=per_rover_path(args.record, ns),
            foxglove_port=args.foxglove if i == 0 else None))  # one bridge sees all rovers
    return cfgs


def main(argv: Sequence[str] | None = None) -> int:
    """Launch the graph (command line); the exit code of EXIT_CODES."""
    use_fast_discovery()  # before this process's first DDS participant (rover_bringup.dds)
    args = parser().parse_args(argv)
    for opt, val in (('--wall-timeout', args.wall_timeout),
                     ('--stall-timeout', args.stall_timeout)):
        if not (math.isfinite(val) and val > 0):
            print(f'{PROG}: error: {opt} must be a finite number > 0, got {val}',
                  file=sys.stderr)
            return 2
    try:
        claim = claim_domain(args.domain)
    except DomainError as exc:
        print(f'{PROG}: error: {exc}', file=sys.stderr)
        return 2
    try:
        os.environ['ROS_DOMAIN_ID'] = str(claim.domain_id)  # this process and its children
        if claim.source == 'auto':
            os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')
        if not args.quiet:
            print(f'[launch] ROS domain {claim.domain_id} ({claim.source}); to look at the '
                  f'graph: export ROS_DOMAIN_ID={claim.domain_id}', flush=True)
        cfgs = configs(args)
        results = launch_rovers(cfgs)
    except (ParamError, ScenarioError, RunError, ValueError, RecorderError,
            WriterError) as exc:  # a recording that cannot start is a usage error too
        print(f'{PROG}: error: {exc}', file=sys.stderr)
        return 2
    finally:
        claim.release()
    for summary, _rows in results:
        summary['graph']['ros_domain'] = claim.summary()
    if not args.rover:
        (summary, rows), = results
        return report(summary, rows, args.json, args.trajectory)
    codes = []
    for c, (summary, rows) in zip(cfgs, results):
        print(f'== rover {c.namespace} ({c.scenario})')
        codes.append(report(summary, rows, per_rover_path(args.json, c.namespace),
                            per_rover_path(args.trajectory, c.namespace)))
    code = max(codes)  # 0 only when every rover reached its goal
    print(f'exit code {code} (the largest of the rovers\' {codes})')
    return code


def hiccup_line(g: dict[str, Any]) -> str:
    """Return the line on the run's pauses: given-up steps, late commands, overruns ('' none)."""
    sim = g.get('simulator') or {}
    parts = []
    if g.get('steps_lost_by_monitor'):
        times = ', '.join(f'{t:.2f}' for t in g.get('lost_step_times_s', [])[:5])
        parts.append(f"{g['steps_lost_by_monitor']} steps given up by the monitor (t={times}"
                     f"{' ...' if g['steps_lost_by_monitor'] > 5 else ''} s)")
    if sim.get('late_commands'):
        parts.append(f"{sim['late_commands']} late commands")
    if sim.get('overruns'):
        parts.append(f"{sim['overruns']} simulator overruns (longest gap "
                     f"{sim.get('longest_gap_s', 0.0):.2f} s)")
    if not parts:
        return ''
    return (f"  hiccups: {'; '.join(parts)}; longest wait for a step "
            f"{g.get('longest_step_wait_s', 0.0):.2f} s")


def foreign_line(g: dict[str, Any]) -> str:
    """Return the line on foreign publishers seen, with the messages taken meanwhile ('' none)."""
    seen = g.get('foreign_publishers') or {}
    if not seen:
        return ''
    taken = (g.get('simulator') or {}).get('foreign_messages') or {}
    return ('  foreign publishers: ' + '; '.join(
        f"{t}: {', '.join(v)}" + (f' ({taken[t]} messages taken by the simulator while it was '
                                  f'there)' if taken.get(t) else '')
        for t, v in seen.items()))


def report(summary: dict[str, Any], rows: list[dict[str, float]], json_path: str | None,
           trajectory_path: str | None) -> int:
    """Print one rover's summary, write its JSON/CSV; its exit code."""
    print(format_summary(summary))
    print(f"  ended by: {summary['graph']['end_reason']}")
    hiccups = hiccup_line(summary['graph'])
    if hiccups:
        print(hiccups)
    foreign = foreign_line(summary['graph'])
    if foreign:
        print(foreign)
    if 'recording' in summary:
        rec = summary['recording']
        print(f"  recorded to {rec.get('path')}: {rec.get('total_recorded')} messages"
              + (f", {rec['lost']} lost" if rec.get('lost') is not None else '')
              + (f", {rec['lost_from_failed_node']} of the failed node's last messages not"
                 f" recorded" if rec.get('lost_from_failed_node') else ''))
        for topic, c in rec['topics'].items():
            print(f"    {topic:28s} recorded {c['recorded']:6d}"
                  + (f" / published {c['published']:6d}" if 'published' in c else '')
                  + (f"  ({c['published'] - c['recorded']} lost)"
                     if c.get('published', 0) > c['recorded'] else ''))
        if not rec.get('published_counted'):
            print('    (many processes: published = the most any subscriber saw; simulator topics '
                  'once per step)')
    if json_path:
        Path(json_path).parent.mkdir(parents=True, exist_ok=True)
        Path(json_path).write_text(json.dumps(summary, indent=2) + '\n')
        print(f'summary written to {json_path}')
    if trajectory_path:
        write_trajectory(trajectory_path, rows)
        print(f'trajectory written to {trajectory_path}')
    code = int(summary['graph']['exit_code'])
    print(f"  exit code {code} ({summary['graph']['end_kind']})")
    return code


if __name__ == '__main__':
    sys.exit(main())
