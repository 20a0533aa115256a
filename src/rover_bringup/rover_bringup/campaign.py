"""Campaigns: many headless runs on random worlds, scored on the true state.

    python -m rover_bringup.campaign --n N --seed S [--jobs J] [--engine local|dask]
        [--scheduler ADDR] [--worlds standard|hard|long|goalside|mixed|goalside_grid]
        [--profile NAME]
        [--set node.param=v ...] [--scenarios DIR] [--params P] [--report-only] --out DIR

Writes, under ``--out DIR``:

* ``scenarios/world_NNNN.yaml``: every generated world (``rover_bringup.worlds``), so that
  any run re-runs with ``python -m rover_bringup.headless --scenario FILE`` or the launcher;
* ``results.jsonl``: one row per run, in world order. A row is the run's summary
  (``rover_bringup.metrics.summarize``) without its wall-clock fields, plus the world's
  index, file and range, so the same seed gives identical rows whatever ``--jobs`` or
  ``--engine`` (wall times go to ``timing.json``);
* ``report.md``: the success table, the targets per world profile, every run that misses a
  per-run target, the re-localised runs apart, and PNG plots beside it
  (``rover_bringup.campaign_report``: :func:`~rover_bringup.campaign_report.write_report`;
  ``--report-only`` rewrites it from ``results.jsonl``).

Engines: ``local`` (default) is a process pool of ``--jobs`` workers (``--jobs 1`` runs in
this process). ``dask`` uses Dask distributed (optional extra, ``requirements-dask.txt``):
a ``LocalCluster`` of ``--jobs`` single-threaded worker processes, or the running cluster
at ``--scheduler ADDR`` (its workers need this workspace on their ``PYTHONPATH``).
"""
from __future__ import annotations

import argparse
import json
import os
import signal
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Iterator, Mapping, Sequence

from rover_bringup.campaign_report import aggregate as aggregate  # re-exported (callers)
from rover_bringup.campaign_report import success_table, write_report
from rover_bringup.config import RunError, default_config_path, resolve_all
from rover_bringup.profiles import overrides_from_args
from rover_bringup.runner import run
from rover_bringup.worlds import (PROFILES, WorldError, generate_world, goalside_grid,
                                  profile_for, write_scenario)
from rover_common.params import ParamError
from rover_common.scenario import ScenarioError, load_scenario

WALL_FIELDS = ('wall_time_s', 'realtime_factor')
GRID = 'goalside_grid'   # --worlds: the fixed grid of issue 17's hazard-by-the-goal worlds


class CampaignError(ValueError):
    """A campaign cannot be configured or run."""


@dataclass(frozen=True)
class Task:
    """One run of a campaign: a world file with the campaign's parameters."""

    index: int
    scenario: str
    worlds: str
    params: str
    overrides: Mapping[str, Mapping[str, Any]]


def run_task(task: Task) -> dict[str, Any]:
    """Run one world headless; the campaign row (deterministic) and its wall time."""
    t0 = time.perf_counter()
    values = resolve_all(task.params, task.scenario, task.overrides)
    summary = run(values, keep_rows=False).summary
    row = {k: v for k, v in summary.items() if k not in WALL_FIELDS}
    row.update(index=task.index, world_file=Path(task.scenario).name, worlds=task.worlds)
    return {'row': row, 'wall_s': time.perf_counter() - t0}


def _local(tasks: Sequence[Task], jobs: int) -> Iterator[dict[str, Any]]:
    if jobs <= 1:
        for t in tasks:
            yield run_task(t)
        return
    from concurrent.futures import ProcessPoolExecutor, as_completed
    with ProcessPoolExecutor(max_workers=jobs) as pool:
        futures = [pool.submit(run_task, t) for t in tasks]
        try:
            for fut in as_completed(futures):
                yield fut.result()
        except BaseException:
            for fut in futures:
                fut.cancel()
            raise


def _dask(tasks: Sequence[Task], jobs: int, scheduler: str | None) -> Iterator[dict[str, Any]]:
    try:
        from distributed import Client, LocalCluster, as_completed
    except ImportError as exc:
        raise CampaignError('--engine dask needs the Dask extra: '
                            'pip install -r requirements-dask.txt') from exc
    cluster = None
    if scheduler:
        client = Client(scheduler, timeout='10s')
    else:
        cluster = LocalCluster(n_workers=max(1, jobs), threads_per_worker=1, processes=True,
                               dashboard_address=None, silence_logs=40)
        client = Client(cluster)
    try:
        futures = client.map(run_task, list(tasks), pure=False)
        for fut in as_completed(futures):
            yield fut.result()
    finally:
        client.close()
        if cluster is not None:
            cluster.close()


def execute(tasks: Sequence[Task], *, engine: str = 'local', jobs: int = 1,
            scheduler: str | None = None,
            progress: bool = False) -> tuple[list[dict], list[float]]:
    """Run every task; rows sorted by world index, and the wall time of each run."""
    if engine == 'local':
        stream: Iterable[dict[str, Any]] = _local(tasks, jobs)
    elif engine == 'dask':
        stream = _dask(tasks, jobs, scheduler)
    else:
        raise CampaignError(f"engine must be 'local' or 'dask', got {engine!r}")
    bar = None
    if progress:
        from tqdm import tqdm
        bar = tqdm(total=len(tasks), unit='run', desc='campaign', file=sys.stderr,
                   dynamic_ncols=True)
    out, walls = [], []
    ok = 0
    try:
        for res in stream:
            out.append(res['row'])
            walls.append(res['wall_s'])
            ok += bool(res['row']['success'])
            if bar is not None:
                bar.set_postfix_str(f'success {ok}/{len(out)}')
                bar.update(1)
    finally:
        if bar is not None:
            bar.close()
    out.sort(key=lambda r: r['index'])
    return out, walls


# ----------------------------------------------------------------------------- command line


def build_tasks(*, n: int, seed: int, worlds: str, out: Path, scenarios: str | None,
                params: str, overrides: Mapping[str, Mapping[str, Any]]) -> list[Task]:
    """Generate (or list) the worlds and write them under ``out/scenarios``."""
    if scenarios:
        files = sorted(Path(scenarios).glob('*.yaml'))
        if not files:
            raise CampaignError(f'no *.yaml scenario files in {scenarios}')
        for f in files:
            load_scenario(f)  # fail early, naming the file
        files = files[:n] if n else files
        return [Task(i, str(f), 'given', params, overrides) for i, f in enumerate(files)]
    if worlds == GRID:
        grid = goalside_grid()
        grid = grid[:n] if n else grid
        return [Task(i, str(write_scenario(s, out / 'scenarios' / f'world_{i:04d}.yaml')),
                     GRID, params, overrides) for i, s in enumerate(grid)]
    if n <= 0:
        raise CampaignError(f'--n must be > 0, got {n}')
    tasks = []
    for i in range(n):
        prof = profile_for(i, worlds)
        path = write_scenario(generate_world(seed, i, prof),
                              out / 'scenarios' / f'world_{i:04d}.yaml')
        tasks.append(Task(i, str(path), prof, params, overrides))
    return tasks


def _report_only(out: Path, *, scenarios: str | None, rerun_args: Sequence[str]) -> int:
    """Rewrite ``out/report.md`` and its plots from ``out/results.jsonl``; the exit status."""
    results = out / 'results.jsonl'
    try:
        rows = [json.loads(line) for line in results.read_text().splitlines() if line.strip()]
    except OSError as exc:
        print(f'campaign: error: cannot read {results}: {exc.strerror or exc}', file=sys.stderr)
        return 2
    except ValueError as exc:
        print(f'campaign: error: {results}: not JSON lines ({exc})', file=sys.stderr)
        return 2
    if not rows:
        print(f'campaign: error: {results} has no rows', file=sys.stderr)
        return 2
    command = 'unknown (report rewritten with --report-only)'
    old = out / 'report.md'
    if old.is_file():
        for line in old.read_text().splitlines():
            if line.startswith('Command: `') and line.endswith('`'):
                command = line[len('Command: `'):-1]
                break
    write_report(rows, out, command=command, scenarios_dir=scenarios, rerun_args=rerun_args)
    print(f'{len(rows)} rows; report {old}')
    return 0


def main(argv: Sequence[str] | None = None) -> int:
    """Run the campaign from the command line; return the exit status."""
    ap = argparse.ArgumentParser(prog='campaign', description=__doc__.split('\n\n')[0])
    ap.add_argument('--n', type=int, default=0,
                    help='number of worlds (all files with --scenarios)')
    ap.add_argument('--seed', type=int, default=1,
                    help='campaign seed: world i comes from [seed, i]')
    ap.add_argument('--jobs', type=int, default=os.cpu_count() or 1)
    ap.add_argument('--engine', choices=('local', 'dask'), default='local')
    ap.add_argument('--scheduler', help='address of a running Dask scheduler (engine dask)')
    ap.add_argument('--worlds', choices=(*PROFILES, 'mixed', GRID), default='mixed',
                    help='range of the generated worlds (mixed alternates standard and hard; '
                         f'{GRID}: the fixed grid of 63 worlds, --n the first n; see '
                         'rover_bringup.worlds)')
    ap.add_argument('--profile', action='append', default=[],
                    help='named parameter profile from config/profiles.yaml (e.g. paper)')
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE')
    ap.add_argument('--scenarios', help='run the scenario files of this directory instead')
    ap.add_argument('--params', default=str(default_config_path('params.yaml')))
    ap.add_argument('--out', required=True, help='output directory')
    ap.add_argument('--no-progress', action='store_true')
    ap.add_argument('--report-only', action='store_true',
                    help='run nothing: rewrite report.md and its plots from '
                         '--out DIR/results.jsonl (--scenarios, --params, --profile and --set '
                         'only go into the re-run command)')
    args = ap.parse_args(argv)
    if hasattr(signal, 'SIGPIPE'):
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    out = Path(args.out)
    rerun_args = [*(['--params', args.params]
                    if args.params != str(default_config_path('params.yaml')) else []),
                  *(a for p in args.profile for a in ('--profile', p)),
                  *(a for v in args.set for a in ('--set', v))]
    if args.report_only:
        return _report_only(out, scenarios=args.scenarios, rerun_args=rerun_args)
    try:
        if args.scheduler and args.engine != 'dask':
            raise CampaignError('--scheduler needs --engine dask')
        overrides = overrides_from_args(args.profile, args.set)
        out.mkdir(parents=True, exist_ok=True)
        tasks = build_tasks(n=args.n, seed=args.seed, worlds=args.worlds, out=out,
                            scenarios=args.scenarios, params=args.params, overrides=overrides)
        # every core is built once before the campaign starts: a bad --set fails here, once
        resolve_all(args.params, tasks[0].scenario, overrides)
        t0 = time.perf_counter()
        rows, walls = execute(tasks, engine=args.engine, jobs=args.jobs, scheduler=args.scheduler,
                              progress=not args.no_progress)
        wall = time.perf_counter() - t0
    except (CampaignError, WorldError, ParamError, ScenarioError, RunError, ValueError) as exc:
        print(f'campaign: error: {exc}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print('campaign: interrupted', file=sys.stderr)
        return 130
    with open(out / 'results.jsonl', 'w') as fh:
        for r in rows:
            fh.write(json.dumps(r, sort_keys=True) + '\n')
    (out / 'timing.json').write_text(json.dumps(
        {'engine': args.engine, 'jobs': args.jobs, 'wall_s': wall, 'run_wall_s': walls}) + '\n')
    command = 'python -m rover_bringup.campaign ' + ' '.join(
        sys.argv[1:] if argv is None else list(argv))
    groups = write_report(rows, out, command=command, scenarios_dir=args.scenarios,
                          rerun_args=rerun_args)
    print(success_table(groups))
    a = groups['all']
    print('targets: ' + ', '.join(f'{k}: {"n/a" if v is None else "yes" if v else "NO"}'
                                  for k, v in a['targets'].items()))
    print(f'{len(rows)} runs in {wall:.1f} s wall ({args.engine}, {args.jobs} jobs); '
          f'report {out / "report.md"}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
