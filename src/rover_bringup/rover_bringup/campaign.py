"""Campaigns: many headless runs on random worlds, scored on the true state.

    python -m rover_bringup.campaign --n N --seed S [--jobs J] [--engine local|dask]
        [--scheduler ADDR] [--worlds standard|hard|long|goalside|mixed|goalside_grid]
        [--profile NAME]
        [--set node.param=v ...] [--scenarios DIR] [--params P] --out DIR

Writes, under ``--out DIR``:

* ``scenarios/world_NNNN.yaml``: every generated world (``rover_bringup.worlds``), so that
  any run re-runs with ``python -m rover_bringup.headless --scenario FILE`` or the launcher;
* ``results.jsonl``: one row per run, in world order. A row is the run's summary
  (``rover_bringup.metrics.summarize``) without its wall-clock fields, plus the world's
  index, file and range, so the same seed gives identical rows whatever ``--jobs`` or
  ``--engine`` (wall times go to ``timing.json``);
* ``report.md``: the success table against the targets, with PNG plots beside it: CDFs of
  the true final distance and the penetration, the mean NEES of each run against its band,
  and a goal-time histogram.

Engines: ``local`` (default) is a process pool of ``--jobs`` workers (``--jobs 1`` runs in
this process). ``dask`` uses Dask distributed (optional extra, ``requirements-dask.txt``):
a ``LocalCluster`` of ``--jobs`` single-threaded worker processes, or the running cluster
at ``--scheduler ADDR`` (its workers need this workspace on their ``PYTHONPATH``).
"""
from __future__ import annotations

import argparse
import json
import math
import os
import signal
import statistics
import sys
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Iterable, Iterator, Mapping, Sequence

from rover_bringup.config import RunError, default_config_path, resolve_all
from rover_bringup.runner import run
from rover_bringup.metrics import calibration_band, nees_band
from rover_bringup.profiles import overrides_from_args
from rover_bringup.worlds import (PROFILES, WorldError, generate_world, goalside_grid,
                                  profile_for, write_scenario)
from rover_common.params import ParamError
from rover_common.scenario import ScenarioError, load_scenario

WALL_FIELDS = ('wall_time_s', 'realtime_factor')
GRID = 'goalside_grid'   # --worlds: the fixed grid of issue 17's hazard-by-the-goal worlds
# Targets of issue 8 (ours): name -> (description, test on the aggregate)
SLAM_FINAL_ERROR_M = 0.10
CALIBRATION_MIN = 0.93   # issue 17: true final position inside the 95 % ellipse
RUN_NEES_MAX = 9.35      # issue 17: upper end of the 95 % band of one chi2(3) draw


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


# ----------------------------------------------------------------------------- aggregate


def _frac(rows: Sequence[Mapping[str, Any]], pred: Callable[[Mapping[str, Any]], bool]) -> float:
    return sum(1 for r in rows if pred(r)) / len(rows) if rows else math.nan


def aggregate(rows: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    """Return the campaign's figures, each with the issue-8 target it is judged against."""
    if not rows:
        return {'runs': 0}
    nees = [r['nees_mean'] for r in rows if r.get('nees_mean') is not None]
    lo, hi = nees_band(3, len(nees)) if nees else (math.nan, math.nan)
    nees_mean = statistics.fmean(nees) if nees else math.nan
    ratios = [r['goal_time_over_straight_line_time'] for r in rows
              if r['success'] and r.get('goal_time_over_straight_line_time') is not None
              and not r.get('relocalisations')]   # detours are reported apart
    relocated = [r for r in rows if r.get('relocalisations')]
    entered = [e for r in rows for e in r['entered_regions']]
    late = sum(r['regions_detected_late'] for r in rows)
    dups = [r['duplicate_landmarks'] for r in rows if r.get('duplicate_landmarks') is not None]
    inside = [r['final_inside_ellipse_95'] for r in rows
              if r.get('final_inside_ellipse_95') is not None]
    cal_lo, cal_hi = calibration_band(len(inside)) if inside else (math.nan, math.nan)
    figures = {
        'runs': len(rows),
        'success': _frac(rows, lambda r: r['success']),
        'goal_reached_estimate': _frac(rows, lambda r: r['goal_reached']),
        'false_claims': sum(bool(r.get('false_claim')) for r in rows),
        'goal_uncertain': _frac(rows, lambda r: r.get('goal_claim') == 'uncertain'),
        'no_progress': sum(1 for r in rows
                           if (r.get('end_reason') or '').startswith('no progress')),
        'relocalised_runs': len(relocated),
        'relocalisation_time_mean_s': (statistics.fmean(r['relocalisation_time_s']
                                                        for r in relocated)
                                       if relocated else None),
        'false_detections': sum(r['false_detections_on_normal_ground'] for r in rows),
        'max_penetration_m': max(r['max_depth_in_rough_m'] for r in rows),
        'regions_entered': len(entered),
        'regions_detected_late': late,
        'max_detection_latency_s': max((e['detection_latency_s'] for e in entered
                                        if e['detection_latency_s'] is not None), default=None),
        'slam_final_error_ok': _frac(rows, lambda r: r['slam_final_position_error_m']
                                     <= SLAM_FINAL_ERROR_M),
        'slam_final_error_p95_m': _quantile([r['slam_final_position_error_m'] for r in rows],
                                            0.95),
        'no_duplicates': (sum(1 for d in dups if d == 0) / len(dups)) if dups else math.nan,
        'max_duplicates': max(dups) if dups else None,
        'nees_mean': nees_mean, 'nees_band_95': [lo, hi],
        'nees_in_band': bool(lo <= nees_mean <= hi) if nees else None,
        'nees_run_median': _quantile(nees, 0.5), 'nees_run_p99': _quantile(nees, 0.99),
        'nees_run_max': max(nees) if nees else math.nan,
        'nees_run_ok': (sum(v <= RUN_NEES_MAX for v in nees) / len(nees)) if nees else math.nan,
        'calibration': (sum(inside) / len(inside)) if inside else math.nan,
        'calibration_band_95': [cal_lo, cal_hi],
        'goal_time_ratio_mean': statistics.fmean(ratios) if ratios else None,
    }
    figures['targets'] = {
        'success >= 98 %': figures['success'] >= 0.98,
        '0 false detections': figures['false_detections'] == 0,
        '0 false claims': figures['false_claims'] == 0,
        'max penetration <= 0.15 m': figures['max_penetration_m'] <= 0.15,
        'every entered region detected within 2 s': late == 0,
        'SLAM final error <= 0.10 m in >= 95 % of runs': figures['slam_final_error_ok'] >= 0.95,
        'no duplicate landmarks in >= 99 % of runs': figures['no_duplicates'] >= 0.99,
        'mean NEES inside its 95 % band': bool(figures['nees_in_band']),
        'calibration >= 93 %': figures['calibration'] >= CALIBRATION_MIN,
        'run mean NEES <= 9.35 in >= 99 % of runs': figures['nees_run_ok'] >= 0.99,
        'mean goal time <= 1.5 x straight line / cruise speed':
            figures['goal_time_ratio_mean'] is not None and figures['goal_time_ratio_mean'] <= 1.5,
    }
    return figures


def _quantile(values: Sequence[float], q: float) -> float:
    v = sorted(values)
    if not v:
        return math.nan
    return v[min(len(v) - 1, max(0, math.ceil(q * len(v)) - 1))]


def _pct(v: float) -> str:
    return 'n/a' if v is None or (isinstance(v, float) and math.isnan(v)) else f'{100 * v:.1f} %'


def _num(v: Any, fmt: str = '.3f') -> str:
    return 'n/a' if v is None or (isinstance(v, float) and math.isnan(v)) else format(v, fmt)


def success_table(groups: Mapping[str, Mapping[str, Any]]) -> str:
    """Markdown table: one row per group of runs (all, standard, hard)."""
    head = ('| worlds | runs | success (truth) | "goal reached" (estimate) | false claims | '
            'uncertain / no progress | relocalised | false det. | '
            'max penetration | entered / late | SLAM final err <= 0.10 m | p95 final err | '
            'no duplicates | mean NEES (band) | run NEES <= 9.35 (p99) | calibration (band) | '
            'goal time / ideal |')
    lines = [head, '|' + '---|' * 17]
    for name, a in groups.items():
        if not a.get('runs'):
            continue
        band = a['nees_band_95']
        lines.append(
            f"| {name} | {a['runs']} | {_pct(a['success'])} | "
            f"{_pct(a['goal_reached_estimate'])} | {a['false_claims']} | "
            f"{_pct(a['goal_uncertain'])} / {a['no_progress']} | {a['relocalised_runs']} | "
            f"{a['false_detections']} | {_num(a['max_penetration_m'])} m | "
            f"{a['regions_entered']} / {a['regions_detected_late']} | "
            f"{_pct(a['slam_final_error_ok'])} | {_num(a['slam_final_error_p95_m'])} m | "
            f"{_pct(a['no_duplicates'])} | {_num(a['nees_mean'], '.2f')} "
            f"({_num(band[0], '.2f')}-{_num(band[1], '.2f')}) | "
            f"{_pct(a['nees_run_ok'])} ({_num(a['nees_run_p99'], '.2f')}) | "
            f"{_pct(a['calibration'])} ({_pct(a['calibration_band_95'][0])}-"
            f"{_pct(a['calibration_band_95'][1])}) | "
            f"{_num(a['goal_time_ratio_mean'], '.2f')} |")
    return '\n'.join(lines)


def _plots(rows: Sequence[Mapping[str, Any]], out: Path) -> list[str]:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt

    names = []

    def cdf(ax: Any, values: Sequence[float], limit: float, label: str) -> None:
        v = sorted(values)
        ax.step(v, [(i + 1) / len(v) for i in range(len(v))], where='post')
        ax.axvline(limit, color='r', ls='--', label=f'limit {limit:g}')
        ax.set_xlabel(label)
        ax.set_ylabel('fraction of runs')
        ax.grid(alpha=0.3)
        ax.legend()

    tol = [r['goal_tolerance_m'] + 0.05 for r in rows]
    for fname, key, limit, label in (
            ('cdf_final_distance.png', 'final_true_distance_to_goal_m', max(tol),
             'true final distance to the goal [m]'),
            ('cdf_penetration.png', 'max_depth_in_rough_m', 0.15, 'true penetration [m]')):
        fig, ax = plt.subplots(figsize=(6, 4))
        cdf(ax, [r[key] for r in rows], limit, label)
        fig.tight_layout()
        fig.savefig(out / fname, dpi=90)
        plt.close(fig)
        names.append(fname)
    nees = [(r['index'], r['nees_mean']) for r in rows if r.get('nees_mean') is not None]
    if nees:
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.semilogy([i for i, _ in nees], [v for _, v in nees], '.', label='run mean NEES')
        lo, hi = rows[0]['nees_band_95']
        ax.axhspan(lo, hi, color='g', alpha=0.1, label='95 % band of one chi2(3) draw')
        m = statistics.fmean(v for _, v in nees)
        clo, chi = nees_band(3, len(nees))
        ax.axhline(m, color='k', label=f'campaign mean {m:.2f}')
        ax.axhspan(clo, chi, color='b', alpha=0.3, label=f'campaign band {clo:.2f}-{chi:.2f}')
        ax.set_xlabel('world index')
        ax.set_ylabel('mean pose NEES (3 dof)')
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(out / 'nees.png', dpi=90)
        plt.close(fig)
        names.append('nees.png')
    times = [r['goal_reached_time_s'] for r in rows if r['goal_reached_time_s'] is not None]
    if times:
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.hist(times, bins=30)
        ax.set_xlabel('goal time (estimate says reached) [s]')
        ax.set_ylabel('runs')
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(out / 'goal_time_hist.png', dpi=90)
        plt.close(fig)
        names.append('goal_time_hist.png')
    return names


def write_report(rows: Sequence[Mapping[str, Any]], out: Path, *, command: str) -> dict[str, Any]:
    """``report.md`` with the success table, the targets and the plots; returns the figures."""
    groups = {'all': aggregate(rows)}
    for w in sorted({r['worlds'] for r in rows}):
        if w != 'given':
            groups[w] = aggregate([r for r in rows if r['worlds'] == w])
    plots = _plots(rows, out) if rows else []
    fails = [r for r in rows if not r['success']]
    lines = ['# Campaign report', '', f'Command: `{command}`', '',
             'Success is judged on the true state (`rover_bringup.metrics`).', '',
             success_table(groups), '', '## Targets (issue 8)', '',
             '| target | met |', '|---|---|']
    lines += [f'| {k} | {"yes" if v else "**no**"} |' for k, v in groups['all']['targets'].items()]
    lines += ['', '## Plots', ''] + [f'![{p}]({p})' for p in plots]
    lines += ['', f'## Failed runs ({len(fails)})', '']
    if fails:
        lines += ['| world | failed checks | true final distance | penetration | SLAM final err |',
                  '|---|---|---|---|---|']
        for r in fails:
            bad = ', '.join(k for k, ok in r['success_checks'].items() if not ok)
            lines.append(f"| scenarios/{r['world_file']} | {bad} | "
                         f"{r['final_true_distance_to_goal_m']:.3f} m | "
                         f"{r['max_depth_in_rough_m']:.3f} m | "
                         f"{r['slam_final_position_error_m']:.3f} m |")
        lines += ['', 'Re-run one: `python -m rover_bringup.headless --scenario '
                  f'{out}/scenarios/<file>` (with the same `--set`/profile).']
    (out / 'report.md').write_text('\n'.join(lines) + '\n')
    return groups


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
    args = ap.parse_args(argv)
    if hasattr(signal, 'SIGPIPE'):
        signal.signal(signal.SIGPIPE, signal.SIG_DFL)
    out = Path(args.out)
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
    groups = write_report(rows, out, command=command)
    print(success_table(groups))
    a = groups['all']
    print('targets: ' + ', '.join(f'{k}: {"yes" if v else "NO"}' for k, v in a['targets'].items()))
    print(f'{len(rows)} runs in {wall:.1f} s wall ({args.engine}, {args.jobs} jobs); '
          f'report {out / "report.md"}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
