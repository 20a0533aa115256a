"""Benchmark of the rover graph (not a test): throughput and real-time latency.

    python bench/bench_graph.py [--no-realtime] [--realtime-duration 60] [--skip-many]

Prints, from one run each on the paper scenario:

* lockstep throughput in simulated seconds per wall second for the headless runner, the graph
  in one process and the graph as one process per node, with their ratios;
* unless ``--no-realtime``: in real-time mode (one process and many processes,
  ``--realtime-duration`` simulated seconds), the latency from the simulator's state message
  to the control command for that step (p50, p99, max) as a fraction of the 0.09 s period,
  and the count of late commands.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
from pathlib import Path
from typing import Any, Sequence

import yaml

os.environ.setdefault('ROS_DOMAIN_ID', str(150 + os.getpid() % 50))
os.environ.setdefault('ROS_AUTOMATIC_DISCOVERY_RANGE', 'LOCALHOST')

from rover_bringup.config import default_config_path, resolve_all  # noqa: E402
from rover_bringup.dds import use_fast_discovery  # noqa: E402
from rover_bringup.launcher import LaunchConfig, launch  # noqa: E402
from rover_bringup.runner import run  # noqa: E402

RATIOS = (('headless', 'one'), ('one', 'many'), ('headless', 'many'))


def lockstep(params: str, scenario: str, modes: Sequence[str]) -> dict[str, float]:
    """Print the lockstep throughput of the headless runner and each graph mode; the rates."""
    rates: dict[str, float] = {}
    h = run(resolve_all(params, scenario)).summary
    rates['headless'] = h['realtime_factor']
    print(f"headless runner:        {h['sim_time_s']:7.2f} sim s in {h['wall_time_s']:6.2f} s "
          f"wall = {rates['headless']:7.1f}x real time")
    for mode in modes:
        s, _ = launch(LaunchConfig(params=params, scenario=scenario, processes=mode, quiet=True))
        rates[mode] = s['realtime_factor']
        print(f"graph, {mode:4s} process(es): {s['sim_time_s']:7.2f} sim s in "
              f"{s['wall_time_s']:6.2f} s wall = {rates[mode]:7.1f}x real time"
              f"  (same end: goal at {s['goal_reached_time_s']} s)")
    print('ratios: ' + ', '.join(f'{a}/{b} = {rates[a] / rates[b]:.2f}' for a, b in RATIOS
                                 if a in rates and b in rates))
    return rates


def realtime(params: str, scenario: str, modes: Sequence[str], duration_s: float) -> None:
    """Print the real-time latency figures of each graph mode."""
    doc = yaml.safe_load(Path(scenario).read_text())
    doc['scenario']['duration_s'] = duration_s
    tmp = Path(tempfile.mkdtemp(prefix='rover_bench_')) / 'scenario_rt.yaml'
    tmp.write_text(yaml.safe_dump(doc))
    for mode in modes:
        s, _ = launch(LaunchConfig(params=params, scenario=str(tmp), processes=mode,
                                   clock='realtime', quiet=True,
                                   wall_timeout_s=duration_s * 3 + 60))
        st: dict[str, Any] = s['graph']['simulator']
        period = st['period_s']

        def frac(v: float | None) -> str:
            if v is None:
                return 'n/a'
            return f'{v * 1e3:6.2f} ms = {100 * v / period:5.2f} % of the period'
        print(f"real time, {mode:4s} process(es), {s['sim_time_s']:.1f} s: latency p50 "
              f"{frac(st['latency_p50_s'])}, p99 {frac(st['latency_p99_s'])}, max "
              f"{frac(st['latency_max_s'])}; late commands {st['late_commands']} of "
              f"{st['published_steps']} steps")


def main(argv: Sequence[str] | None = None) -> int:
    """Run the benchmark (command line)."""
    use_fast_discovery()  # as the launcher's command line does (rover_bringup.dds)
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--no-realtime', action='store_true',
                    help='print the lockstep figures alone (no real-time runs)')
    ap.add_argument('--realtime-duration', type=float, default=60.0)
    ap.add_argument('--skip-many', action='store_true')
    args = ap.parse_args(argv)
    params = str(default_config_path('params.yaml'))
    scenario = str(default_config_path('scenario_paper.yaml'))
    modes = ['one'] + ([] if args.skip_many else ['many'])
    lockstep(params, scenario, modes)
    if not args.no_realtime:
        realtime(params, scenario, modes, args.realtime_duration)
    return 0


if __name__ == '__main__':
    sys.exit(main())
