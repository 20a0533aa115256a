"""The campaign report: figures, targets, the runs that miss one, and the plots (pure: no rclpy).

:func:`write_report` writes ``report.md`` beside a campaign's ``results.jsonl``
(``rover_bringup.campaign`` runs the worlds and calls it, also with ``--report-only``):

* the success table (:func:`success_table`) of every group of runs (all, then each world
  profile), from :func:`aggregate`: each figure with the target of issue 8 or 17 it is judged
  against;
* the success the filter predicts per world profile (:func:`predicted_table`: the mean of the
  runs' ``predicted_success_probability``, ``rover_bringup.metrics``) beside the measured
  success and its target;
* the targets per world profile (``## Targets (issues 8 and 17)``);
* **every run that misses a per-run target** (:data:`RUN_TARGETS`, :func:`run_misses`) with
  the target, the measured value, its world file and seed and the command that re-runs it
  (:func:`misses_section`), the re-localised runs apart (:func:`relocalised_section`);
* PNG plots beside it: CDFs of the true final distance, the penetration and the SLAM final
  error, the mean NEES of each run against its band, and a histogram of goal time / ideal time
  (re-localised runs in their own colour, their re-localising time taken out).
"""
from __future__ import annotations

import math
import shlex
import statistics
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Callable, Mapping, Sequence

from rover_bringup.metrics import (DETECTION_DEADLINE_S, MAX_PENETRATION_M, SLAM_FINAL_ERROR_M,
                                   SUCCESS_MARGIN_M, calibration_band, nees_band)
from rover_guidance.goal_claim import CHI2_2_95

# Targets of issue 8 (ours) and issue 17
CALIBRATION_MIN = 0.93   # issue 17: true final position inside the 95 % ellipse
RUN_NEES_MAX = 9.35      # issue 17: upper end of the 95 % band of one chi2(3) draw
GOAL_TIME_RATIO_MAX = 1.3   # issue 17: goal time / ideal on the standard profile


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
    std = [r['goal_time_over_straight_line_time'] for r in rows
           if r.get('worlds') == 'standard' and r['success']
           and r.get('goal_time_over_straight_line_time') is not None
           and not r.get('relocalisations')]
    standard = statistics.fmean(std) if std else None
    entered = [e for r in rows for e in r['entered_regions']]
    late = sum(r['regions_detected_late'] for r in rows)
    dups = [r['duplicate_landmarks'] for r in rows if r.get('duplicate_landmarks') is not None]
    inside = [r['final_inside_ellipse_95'] for r in rows
              if r.get('final_inside_ellipse_95') is not None]
    cal_lo, cal_hi = calibration_band(len(inside)) if inside else (math.nan, math.nan)
    predicted = [r['predicted_success_probability'] for r in rows
                 if r.get('predicted_success_probability') is not None]
    predicted_slam = [r['predicted_slam_final_error_ok_probability'] for r in rows
                      if r.get('predicted_slam_final_error_ok_probability') is not None]
    checked = [r['success_checks']['true_goal'] for r in rows
               if 'true_goal' in (r.get('success_checks') or {})]
    # issue 17: success by truth >= 99 % on every profile, >= 97 % on `long` (physics may forbid)
    success_min = 0.97 if all(r.get('worlds') == 'long' for r in rows) else 0.99
    figures = {
        'runs': len(rows),
        'success': _frac(rows, lambda r: r['success']), 'success_target': success_min,
        'true_goal': (sum(checked) / len(checked)) if checked else math.nan,
        'predicted_success': statistics.fmean(predicted) if predicted else None,
        'predicted_runs': len(predicted),
        'predicted_slam_final_error_ok': (statistics.fmean(predicted_slam) if predicted_slam
                                          else None),
        'predicted_slam_runs': len(predicted_slam),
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
        'goal_time_ratio_mean_standard': standard,
    }
    figures['targets'] = {
        'success >= 99 % (long: 97 %)': figures['success'] >= success_min,
        '0 false detections': figures['false_detections'] == 0,
        '0 false claims': figures['false_claims'] == 0,
        'max penetration <= 0.15 m': figures['max_penetration_m'] <= 0.15,
        'every entered region detected within 2 s': late == 0,
        'SLAM final error <= 0.10 m in >= 95 % of runs': figures['slam_final_error_ok'] >= 0.95,
        'no duplicate landmarks in >= 99 % of runs': figures['no_duplicates'] >= 0.99,
        'mean NEES inside its 95 % band': bool(figures['nees_in_band']),
        'calibration >= 93 %': figures['calibration'] >= CALIBRATION_MIN if inside else None,
        'run mean NEES <= 9.35 in >= 99 % of runs': figures['nees_run_ok'] >= 0.99,
        'mean goal time <= 1.5 x straight line / cruise speed':
            None if not ratios else figures['goal_time_ratio_mean'] <= 1.5,
        # issue 17: on the standard profile (None: no standard world here)
        f'mean goal time / ideal <= {GOAL_TIME_RATIO_MAX:g} on standard worlds':
            None if standard is None else standard <= GOAL_TIME_RATIO_MAX,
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


def _predicted(mean: float | None, n: int, runs: int) -> str:
    """Show a mean predicted probability with two decimals (99.99 % is not 100 %), or why none."""
    if not n or mean is None:
        return 'n/a (not in these rows)'
    shown = '> 99.99 %' if 0.9999 < mean < 1.0 else f'{100 * mean:.2f} %'
    return shown if n == runs else f'{shown} ({n} runs)'


def predicted_table(groups: Mapping[str, Mapping[str, Any]]) -> list[str]:
    """Report lines: per group, the success the filter predicts beside the measured one."""
    lines = ['## Predicted success (issue 17)', '',
             'Predicted is the mean over the runs of the probability, under each run\'s final '
             'estimate N(p_hat, P_xy), that the true position is within tolerance + 0.05 m of '
             'the goal (`predicted_success_probability`): the rate of that check of success a '
             'calibrated filter predicts for these worlds, so a target above it asks more than '
             'the rover\'s own final uncertainty allows. The same for the SLAM final error: the '
             'mean probability under N(0, P_xy) that it is at most 0.10 m '
             '(`predicted_slam_final_error_ok_probability`).', '',
             '| worlds | runs | success (truth) | target | true final distance <= tol + 0.05 m '
             '| predicted by the filter | SLAM final error <= 0.10 m | predicted by the filter |',
             '|---|---|---|---|---|---|---|---|']
    for name, a in groups.items():
        if not a.get('runs'):
            continue
        predicted = _predicted(a['predicted_success'], a['predicted_runs'], a['runs'])
        slam = _predicted(a['predicted_slam_final_error_ok'], a['predicted_slam_runs'], a['runs'])
        lines.append(f"| {name} | {a['runs']} | {_pct(a['success'])} | "
                     f"{_pct(a['success_target'])} | {_pct(a['true_goal'])} | {predicted} | "
                     f"{_pct(a['slam_final_error_ok'])} | {slam} |")
    return lines


# ----------------------------------------------------------------------------- per-run targets


@dataclass(frozen=True)
class RunTarget:
    """A target every run is held to: its name, what the campaign allows, how a miss reads."""

    name: str
    campaign: str                                      # the campaign-level target (report)
    field: str                                         # the row field it needs
    missed: Callable[[Mapping[str, Any]], str | None]  # the measured value if missed, else None
    apart: bool = False   # a target on the campaign's mean: its misses get their own list


def _ideal_time_s(r: Mapping[str, Any]) -> float | None:
    d, v = r.get('straight_line_distance_m'), r.get('cruise_speed_mps')
    return d / v if d and v else None


def ratio_without_relocalising(r: Mapping[str, Any]) -> float | None:
    """Goal time / ideal with the re-localising time (goal status 2) taken out of the goal time.

    The drive back from the landmark to the goal stays in. None without a goal time or ideal.
    """
    t, ideal = r.get('goal_reached_time_s'), _ideal_time_s(r)
    if t is None or ideal is None:
        return None
    return (t - (r.get('relocalisation_time_s') or 0.0)) / ideal


def _miss_distance(r: Mapping[str, Any]) -> str | None:
    if (r.get('success_checks') or {}).get('true_goal', True):
        return None
    return (f"{r['final_true_distance_to_goal_m']:.3f} m > "
            f"{r['goal_tolerance_m'] + SUCCESS_MARGIN_M:.2f} m")


def _miss_false_detection(r: Mapping[str, Any]) -> str | None:
    n = r.get('false_detections_on_normal_ground') or 0
    if not n:
        return None
    at = ', '.join(f"{o['t_s']:.2f}" for o in r.get('detection_onsets', ())
                   if not o['on_rough_ground'])
    return f'{n} onset(s) on normal ground' + (f' at t = {at} s' if at else '')


def _miss_penetration(r: Mapping[str, Any]) -> str | None:
    p = r['max_depth_in_rough_m']
    return f'{p:.3f} m' if p > MAX_PENETRATION_M else None


def _miss_late(r: Mapping[str, Any]) -> str | None:
    late = [e for e in r.get('entered_regions', ())
            if e['detection_latency_s'] is None or e['detection_latency_s'] > DETECTION_DEADLINE_S]
    return ' and '.join(
        f"region {e['region']} entered at {e['entry_time_s']:.2f} s, "
        + ('never detected' if e['detection_latency_s'] is None
           else f"detected {e['detection_latency_s']:.2f} s later") for e in late) or None


def _miss_slam(r: Mapping[str, Any]) -> str | None:
    e = r['slam_final_position_error_m']
    return f'{e:.3f} m' if e > SLAM_FINAL_ERROR_M else None


def _miss_duplicates(r: Mapping[str, Any]) -> str | None:
    d = r.get('duplicate_landmarks')
    return (f"{d} ({r['landmarks_mapped']} mapped for {r['landmarks_true']} true)"
            if d else None)


def _miss_nees(r: Mapping[str, Any]) -> str | None:
    v = r.get('nees_mean')
    return f'{v:.2f}' if v is not None and v > RUN_NEES_MAX else None


def _miss_ellipse(r: Mapping[str, Any]) -> str | None:
    if r.get('final_inside_ellipse_95') is not False:
        return None
    radius = r.get('final_radius95_m')
    return (f"position NEES {r['final_position_nees']:.2f} > {CHI2_2_95:.2f} "
            f"(error {r['slam_final_position_error_m']:.3f} m, 95 % radius "
            f"{_num(radius)} m)")


def _miss_false_claim(r: Mapping[str, Any]) -> str | None:
    if not r.get('false_claim'):
        return None
    return f"\"goal reached\" {r['final_true_distance_to_goal_m']:.3f} m from the goal by truth"


def _miss_claim(r: Mapping[str, Any]) -> str | None:
    if 'goal_claim' not in r or r['goal_claim'] == 'reached':
        return None      # rows from before issue 17 have no claim
    reason = r.get('end_reason')
    if reason == 'duration':
        reason = f"duration {r['sim_time_s']:g} s reached"
    return reason or ('uncertain' if r['goal_claim'] == 'uncertain' else 'no goal claim')


def _miss_ratio(r: Mapping[str, Any]) -> str | None:
    ratio = r.get('goal_time_over_straight_line_time')
    if r.get('relocalisations') or ratio is None or ratio <= GOAL_TIME_RATIO_MAX:
        return None      # re-localised runs are reported apart
    return (f"{ratio:.2f} (goal {r['goal_reached_time_s']:.1f} s, "
            f"ideal {_ideal_time_s(r):.1f} s)")


RUN_TARGETS: tuple[RunTarget, ...] = (
    RunTarget('success: true final distance <= tol + 0.05 m', 'success >= 99 % (long: 97 %)',
              'success_checks', _miss_distance),
    RunTarget('success: no false detection', '0', 'false_detections_on_normal_ground',
              _miss_false_detection),
    RunTarget('success: penetration <= 0.15 m', 'max <= 0.15 m', 'max_depth_in_rough_m',
              _miss_penetration),
    RunTarget('success: entered region detected within 2 s', '0 late', 'entered_regions',
              _miss_late),
    RunTarget('SLAM final error <= 0.10 m', '>= 95 % of runs', 'slam_final_position_error_m',
              _miss_slam),
    RunTarget('no duplicate landmarks', '>= 99 % of runs', 'duplicate_landmarks',
              _miss_duplicates),
    RunTarget('run mean NEES <= 9.35', '>= 99 % of runs', 'nees_mean', _miss_nees),
    RunTarget('true final position inside the 95 % ellipse',
              '>= 93 % of runs (5 % miss by chance)', 'final_inside_ellipse_95', _miss_ellipse),
    RunTarget('no false claim', '0', 'false_claim', _miss_false_claim),
    RunTarget('ends with a certain goal claim', 'counted: uncertain / no progress',
              'goal_claim', _miss_claim),
    RunTarget('goal time / ideal <= 1.3', 'mean <= 1.3 on standard worlds',
              'goal_time_over_straight_line_time', _miss_ratio, apart=True),
)


def run_misses(row: Mapping[str, Any]) -> list[tuple[str, str]]:
    """Return the per-run targets ``row`` misses, as (target, measured value), in order."""
    out = []
    for target in RUN_TARGETS:
        measured = target.missed(row)
        if measured is not None:
            out.append((target.name, measured))
    return out


# ----------------------------------------------------------------------------- report


def _plots(rows: Sequence[Mapping[str, Any]], out: Path) -> list[str]:
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    names = []

    def save(fig: Any, fname: str) -> None:
        fig.tight_layout()
        fig.savefig(out / fname, dpi=90)
        plt.close(fig)
        names.append(fname)

    def cdf(ax: Any, values: Sequence[float], limit: float, label: str,
            fraction: float | None = None) -> None:
        v = sorted(values)
        ax.step(v, [(i + 1) / len(v) for i in range(len(v))], where='post',
                label=f'{len(v)} runs')
        ax.axvline(limit, color='r', ls='--', label=f'limit {limit:g} m')
        if fraction is not None:
            ax.axhline(fraction, color='tab:gray', ls=':',
                       label=f'target: {100 * fraction:g} % of runs within the limit')
        ax.set_xlabel(label)
        ax.set_ylabel('fraction of runs')
        ax.set_ylim(0.0, 1.02)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)

    tol = [r['goal_tolerance_m'] + SUCCESS_MARGIN_M for r in rows]
    for fname, key, limit, label, fraction in (
            ('cdf_final_distance.png', 'final_true_distance_to_goal_m', max(tol),
             'true final distance to the goal [m]', None),
            ('cdf_penetration.png', 'max_depth_in_rough_m', MAX_PENETRATION_M,
             'true penetration [m]', None),
            ('cdf_slam_final_error.png', 'slam_final_position_error_m', SLAM_FINAL_ERROR_M,
             'SLAM final position error (estimate - truth) [m]', 0.95)):
        fig, ax = plt.subplots(figsize=(6, 4))
        cdf(ax, [r[key] for r in rows], limit, label, fraction)
        save(fig, fname)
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
        ax.xaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel('world index')
        ax.set_ylabel('mean pose NEES (3 dof)')
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7)
        save(fig, 'nees.png')
    plain = [r['goal_time_over_straight_line_time'] for r in rows
             if r.get('goal_time_over_straight_line_time') is not None
             and not r.get('relocalisations')]
    detoured = [v for v in (ratio_without_relocalising(r) for r in rows
                            if r.get('relocalisations')) if v is not None]
    if plain or detoured:
        fig, ax = plt.subplots(figsize=(6, 4))
        data, labels = [], []
        if plain:
            data.append(plain)
            labels.append(f'{len(plain)} runs without a detour')
        if detoured:
            data.append(detoured)
            labels.append(f'{len(detoured)} re-localised runs, re-localising time taken out')
        ax.hist(data, bins=30, stacked=True, label=labels)
        ax.axvline(GOAL_TIME_RATIO_MAX, color='r', ls='--',
                   label=f'target {GOAL_TIME_RATIO_MAX:g} (issue 17, standard worlds)')
        ax.yaxis.set_major_locator(MaxNLocator(integer=True))
        ax.set_xlabel('goal time / ideal time (straight line / cruise speed)')
        ax.set_ylabel('runs')
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        save(fig, 'goal_time_ratio.png')
    return names


def _met(v: bool | None) -> str:
    return 'n/a' if v is None else 'yes' if v else '**no**'


def _cell(text: Any) -> str:
    return str(text).replace('|', '\\|')


def misses_section(rows: Sequence[Mapping[str, Any]], *, scenarios: str,
                   scenarios_dir: Path, rerun_args: Sequence[str] = ()) -> list[str]:
    """Report lines: every run that misses a per-run target, with what it missed.

    ``scenarios`` names the directory of the world files in the tables, ``scenarios_dir`` is
    that directory for the re-run command, ``rerun_args`` the headless runner's arguments
    besides ``--scenario`` (``--params``, ``--profile``, ``--set``). A run missing only
    targets held ``apart`` (goal time / ideal, a target on the mean) is listed in a list of
    its own, slowest first.
    """
    apart = {t.name for t in RUN_TARGETS if t.apart}
    missed = [(r, m) for r, m in ((r, run_misses(r)) for r in rows) if m]
    main = [(r, m) for r, m in missed if any(name not in apart for name, _ in m)]
    slow = [(r, m) for r, m in missed if all(name in apart for name, _ in m)]
    slow.sort(key=lambda rm: -rm[0]['goal_time_over_straight_line_time'])
    lines = [f'## Runs that miss a target ({len(missed)} of {len(rows)})', '',
             'Every run is held to each target below, on the true state. A run that misses '
             'any is listed once, with every target it missed and the measured value. The '
             '"success:" targets together are success by truth. Goal time / ideal is a '
             'target on the mean, so the runs that miss only it are listed apart, slowest '
             'first; re-localised runs are left out of it (next section).', '',
             '| target | campaign target | runs missing |', '|---|---|---|']
    for target in RUN_TARGETS:
        n = sum(1 for _, m in missed if any(name == target.name for name, _ in m))
        count = (f'**{n}**' if n else '0') if any(target.field in r for r in rows) else (
            'n/a (not in these rows)')
        lines.append(f'| {target.name} | {target.campaign} | {count} |')

    def table(entries: Sequence[tuple[Mapping[str, Any], list[tuple[str, str]]]]) -> list[str]:
        out = ['| world file | scenario | seed | missed target: measured |', '|---|---|---|---|']
        for r, m in entries:
            what = '; '.join(f'{name}: {value}' for name, value in m)
            out.append(f"| {scenarios}/{r['world_file']} | {r.get('scenario', '')} | "
                       f"{r.get('seed', '')} | {_cell(what)} |")
        return out
    if main:
        lines += ['', *table(main)]
    if slow:
        lines += ['', f'<details><summary>{len(slow)} runs that miss only goal time / ideal '
                  f'<= {GOAL_TIME_RATIO_MAX:g}, slowest first</summary>', '', *table(slow), '',
                  '</details>']
    if missed:
        rerun = shlex.join(['python', '-m', 'rover_bringup.headless', '--scenario',
                            str(scenarios_dir / (main or slow)[0][0]['world_file']),
                            *rerun_args])
        lines += ['', f'Re-run one (here the first listed): `{rerun}` '
                  '(add `--out PREFIX` for its summary and trajectory). '
                  '`python -m rover_bringup.campaign --scenarios DIR --out OUT` re-runs every '
                  'world file of a directory.']
    return lines


def relocalised_section(rows: Sequence[Mapping[str, Any]], *, scenarios: str) -> list[str]:
    """Report lines: the runs that re-localised (issue 17), reported apart."""
    moved = [r for r in rows if r.get('relocalisations')]
    lines = [f'## Re-localised runs ({len(moved)})', '',
             'Re-localisation detours (issue 17) are reported apart: these runs are left out '
             'of the mean goal time / ideal and of the per-run 1.3 check, and are drawn '
             'separately in `goal_time_ratio.png` with the re-localising time (goal status 2) '
             'taken out of the goal time; the drive back to the goal stays in.']
    if moved:
        lines += ['', '| world file | scenario | seed | detours | re-localising time | '
                  'goal time / ideal | without the re-localising time | how it ended |',
                  '|---|---|---|---|---|---|---|---|']
        for r in moved:
            lines.append(
                f"| {scenarios}/{r['world_file']} | {r.get('scenario', '')} | "
                f"{r.get('seed', '')} | {r['relocalisations']} | "
                f"{r['relocalisation_time_s']:.1f} s | "
                f"{_num(r.get('goal_time_over_straight_line_time'), '.2f')} | "
                f"{_num(ratio_without_relocalising(r), '.2f')} | "
                f"{_cell(r.get('end_reason') or r.get('goal_claim'))} |")
    return lines


def write_report(rows: Sequence[Mapping[str, Any]], out: Path, *, command: str,
                 scenarios_dir: str | Path | None = None,
                 rerun_args: Sequence[str] = ()) -> dict[str, Any]:
    """``report.md`` with the success table, the targets, the misses and the plots.

    ``scenarios_dir``: where the world files are (default ``out/scenarios``);
    ``rerun_args``: the headless runner's arguments besides ``--scenario`` that re-run a world
    as the campaign ran it (``--params``, ``--profile``, ``--set``). Returns the figures.
    """
    groups = {'all': aggregate(rows)}
    for w in sorted({r['worlds'] for r in rows}):
        if w != 'given':
            groups[w] = aggregate([r for r in rows if r['worlds'] == w])
    plots = _plots(rows, out) if rows else []
    scen = Path(scenarios_dir) if scenarios_dir is not None else out / 'scenarios'
    shown = 'scenarios' if scen == out / 'scenarios' else str(scen)
    shown_groups = {k: a for k, a in groups.items() if a.get('runs')}
    lines = ['# Campaign report', '', f'Command: `{command}`', '',
             'Success is judged on the true state (`rover_bringup.metrics`).', '',
             success_table(groups), '', *predicted_table(groups), '',
             '## Targets (issues 8 and 17)', '',
             '| target | ' + ' | '.join(shown_groups) + ' |',
             '|---|' + '---|' * len(shown_groups)]
    for k in groups['all'].get('targets', {}):
        lines.append(f'| {k} | ' + ' | '.join(_met(a['targets'][k])
                                              for a in shown_groups.values()) + ' |')
    lines += ['', *misses_section(rows, scenarios=shown, scenarios_dir=scen,
                                  rerun_args=rerun_args), '',
              *relocalised_section(rows, scenarios=shown), '', '## Plots', '']
    lines += [f'![{p}]({p})' for p in plots]
    (out / 'report.md').write_text('\n'.join(lines) + '\n')
    return groups
