"""Campaigns: identical rows whatever the engine or jobs; random worlds meet the targets.

Rows are identical whatever the engine or the number of jobs; a fixed-seed campaign on random
worlds meets the autonomy targets (judged on the true state).
"""
from __future__ import annotations

import contextlib
import dataclasses
import io
import json
from pathlib import Path

import pytest

from rover_bringup import campaign, worlds

CONFIG = Path(__file__).resolve().parent.parent / 'src' / 'rover_bringup' / 'config'
PARAMS = str(CONFIG / 'params.yaml')

# Both ranges, alternating. Twelve worlds: success >= 95 % then means every run succeeds. Each
# run costs about 4-5 s of CPU; the 24 worlds of seed 2026 made this the suite's longest scope.
# Seed 694: short routes (63 m in all; seed 23's 12 took 79 m): 2128 s simulated, 50 s of CPU
# (seed 23: 2465 s, 59 s). The command line test reads this campaign too (it ran two worlds of
# its own, twice).
CAMPAIGN_WORLDS = 12
CAMPAIGN_SEED = 694


@pytest.fixture(scope='module')
def short_tasks(tmp_path_factory):
    """Four generated worlds cut to 12 s (134 steps), so that each engine runs them quickly."""
    d = tmp_path_factory.mktemp('short')
    tasks = []
    for i in range(4):
        prof = worlds.profile_for(i, 'mixed')
        w = dataclasses.replace(worlds.generate_world(9, i, prof), duration_s=12.0)
        p = worlds.write_scenario(w, d / f'world_{i:04d}.yaml')
        tasks.append(campaign.Task(i, str(p), prof, PARAMS, {}))
    return tasks


def test_rows_identical_across_jobs_and_engines(short_tasks):
    one, _ = campaign.execute(short_tasks, engine='local', jobs=1)
    two, _ = campaign.execute(short_tasks, engine='local', jobs=2)
    dask, _ = campaign.execute(short_tasks, engine='dask', jobs=2)   # LocalCluster, 2 workers
    assert [r['index'] for r in one] == [0, 1, 2, 3]
    dump = [json.dumps(r, sort_keys=True) for r in one]
    assert dump == [json.dumps(r, sort_keys=True) for r in two]
    assert dump == [json.dumps(r, sort_keys=True) for r in dask]
    assert all('wall_time_s' not in r for r in one)


@pytest.fixture(scope='module')
def fixed_campaign(tmp_path_factory):
    """Run the fixed-seed campaign through the command line, with its progress bar and a --set.

    ``simulator.substeps=9`` is the default: the rows are those of the defaults.
    """
    out = tmp_path_factory.mktemp('campaign')
    err = io.StringIO()
    with contextlib.redirect_stderr(err):
        assert campaign.main(['--n', str(CAMPAIGN_WORLDS), '--seed', str(CAMPAIGN_SEED),
                              '--jobs', '2', '--out', str(out),
                              '--set', 'simulator.substeps=9']) == 0, err.getvalue()
    rows = [json.loads(line) for line in (out / 'results.jsonl').read_text().splitlines()]
    return campaign.aggregate(rows), rows, out, err.getvalue()


def test_cli_writes_scenarios_rows_report_and_reruns(fixed_campaign, tmp_path):
    _, rows, out, err = fixed_campaign
    n = CAMPAIGN_WORLDS
    assert 'campaign' in err and f'{n}/{n}' in err               # the progress bar
    assert [r['index'] for r in rows] == list(range(n))
    files = sorted(p.name for p in (out / 'scenarios').iterdir())
    assert files == [f'world_{i:04d}.yaml' for i in range(n)]
    report = (out / 'report.md').read_text()
    assert f'| all | {n} |' in report and 'cdf_final_distance.png' in report
    assert '## Runs that miss a target (' in report and '## Re-localised runs (' in report
    for png in ('cdf_penetration.png', 'cdf_slam_final_error.png', 'goal_time_ratio.png'):
        assert (out / png).stat().st_size > 1000 and f'({png})' in report
    # every listed run re-runs with the campaign's --set
    if '| scenarios/world_' in report:
        assert f'--scenario {out}/scenarios/world_' in report
        assert '--set simulator.substeps=9`' in report
    # --scenarios re-runs the written worlds and gives the same rows (the first two: --n 2)
    again = tmp_path / 'again'
    assert campaign.main(['--scenarios', str(out / 'scenarios'), '--n', '2', '--jobs', '1',
                          '--no-progress', '--out', str(again)]) == 0
    rows2 = [json.loads(line) for line in (again / 'results.jsonl').read_text().splitlines()]
    assert [r['world_file'] for r in rows2] == ['world_0000.yaml', 'world_0001.yaml']
    strip = ('worlds',)
    assert ([{k: v for k, v in r.items() if k not in strip} for r in rows[:2]]
            == [{k: v for k, v in r.items() if k not in strip} for r in rows2])


@pytest.mark.parametrize('argv, message', [
    (['--n', '0'], '--n must be > 0'),
    (['--n', '2', '--set', 'ekf_slam.nope=1'], 'unknown parameter'),
    (['--n', '2', '--profile', 'nope'], 'unknown profile'),
    (['--n', '2', '--scheduler', 'tcp://127.0.0.1:1'], '--scheduler needs --engine dask'),
    (['--report-only'], 'cannot read'),
])
def test_cli_errors_are_one_line(tmp_path, capsys, argv, message):
    assert campaign.main([*argv, '--no-progress', '--out', str(tmp_path / 'x')]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith('campaign: error:') and message in err and '\n' not in err


def test_scenarios_dir_errors_name_the_file(tmp_path, capsys):
    (tmp_path / 'bad.yaml').write_text('scenario: [1, 2')
    assert campaign.main(['--scenarios', str(tmp_path), '--out', str(tmp_path / 'o')]) == 2
    assert 'bad.yaml' in capsys.readouterr().err


def test_fixed_seed_campaign_succeeds_by_truth(fixed_campaign):
    agg, rows, _, _ = fixed_campaign
    failed = [(r['world_file'], [k for k, ok in r['success_checks'].items() if not ok])
              for r in rows if not r['success']]
    assert agg['success'] >= 0.95, failed
    assert agg['false_detections'] == 0
    assert agg['max_penetration_m'] <= 0.15


def test_fixed_seed_campaign_slam_is_consistent_without_duplicates(fixed_campaign):
    agg, rows, _, _ = fixed_campaign
    assert agg['nees_in_band'], (agg['nees_mean'], agg['nees_band_95'])
    assert agg['no_duplicates'] == 1.0, [(r['world_file'], r['duplicate_landmarks']) for r in rows]


# ----------------------------------------------------------------------------- the report


def _row(index: int, **changes):
    """Return a hand-made campaign row of a run that meets every target (tolerance 0.3 m)."""
    row = {
        'index': index, 'world_file': f'world_{index:04d}.yaml', 'worlds': 'standard',
        'scenario': f'standard-7-{index}', 'seed': 1000 + index, 'sim_time_s': 300.0,
        'success': True, 'success_checks': {'true_goal': True, 'no_false_detection': True,
                                            'penetration': True,
                                            'entered_regions_detected': True},
        'goal_tolerance_m': 0.3, 'final_true_distance_to_goal_m': 0.1,
        'goal_reached': True, 'goal_claim': 'reached', 'end_reason': 'goal',
        'false_claim': False, 'goal_reached_time_s': 220.0, 'relocalisations': 0,
        'relocalisation_time_s': 0.0, 'straight_line_distance_m': 8.0,
        'cruise_speed_mps': 0.04, 'goal_time_over_straight_line_time': 1.1,
        'false_detections_on_normal_ground': 0, 'detection_onsets': [],
        'max_depth_in_rough_m': 0.02, 'entered_regions': [], 'regions_detected_late': 0,
        'slam_final_position_error_m': 0.03, 'duplicate_landmarks': 0,
        'landmarks_mapped': 5, 'landmarks_true': 5, 'nees_mean': 2.9,
        'nees_band_95': [0.2158, 9.3484], 'final_position_nees': 1.2,
        'final_inside_ellipse_95': True, 'final_radius95_m': 0.08,
        'predicted_success_probability': 0.98,
    }
    row.update(changes)
    return row


def _report_rows():
    bad = _row(1, success=False, final_true_distance_to_goal_m=0.62,
               success_checks={'true_goal': False, 'no_false_detection': False,
                               'penetration': False, 'entered_regions_detected': False},
               false_claim=True, false_detections_on_normal_ground=1,
               detection_onsets=[{'t_s': 12.34, 'x_m': 1.0, 'y_m': 1.0,
                                  'on_rough_ground': False}],
               max_depth_in_rough_m=0.21, regions_detected_late=1,
               entered_regions=[{'region': 0, 'entry_time_s': 40.0,
                                 'detection_latency_s': None, 'max_depth_m': 0.21}],
               slam_final_position_error_m=0.46, duplicate_landmarks=2, landmarks_mapped=7,
               nees_mean=11.7, final_position_nees=30.1, final_inside_ellipse_95=False,
               final_radius95_m=0.2, goal_time_over_straight_line_time=1.62,
               predicted_success_probability=0.3)
    uncertain = _row(2, worlds='long', goal_reached=False, goal_claim='uncertain',
                     end_reason='goal reached, uncertain (95 % radius 0.34 m)',
                     relocalisations=1, relocalisation_time_s=50.0,
                     goal_reached_time_s=330.0, goal_time_over_straight_line_time=1.65,
                     predicted_success_probability=0.66)
    stuck = _row(3, goal_reached=False, goal_claim=None, end_reason='no progress for 120 s',
                 goal_reached_time_s=None, goal_time_over_straight_line_time=None,
                 predicted_success_probability=None)
    slow = _row(4, goal_reached_time_s=290.0, goal_time_over_straight_line_time=1.45)
    return [_row(0), bad, uncertain, stuck, slow]


def _line_of(report: str, world_file: str) -> str:
    """Return the line of ``world_file`` in the misses section."""
    misses = report[report.index('## Runs that miss'):report.index('## Re-localised runs')]
    lines = [ln for ln in misses.splitlines() if ln.startswith(f'| scenarios/{world_file} ')]
    assert len(lines) == 1, (world_file, lines)
    return lines[0]


@pytest.fixture(scope='module')
def hand_report(tmp_path_factory):
    """Write the report of the hand-made rows; keep its plots' figures open to look at."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    out = tmp_path_factory.mktemp('report')
    (out / 'results.jsonl').write_text(''.join(json.dumps(r) + '\n' for r in _report_rows()))
    (out / 'report.md').write_text('# Campaign report\n\nCommand: `the campaign`\n')
    kept = []
    with pytest.MonkeyPatch.context() as mp:
        mp.setattr(plt, 'close', kept.append)
        assert campaign.main(['--report-only', '--out', str(out),
                              '--set', 'simulator.substeps=9']) == 0
    yield out, (out / 'report.md').read_text(), kept
    for fig in kept:
        plt.close(fig)


def test_report_lists_every_run_that_misses_a_target_with_what_it_missed(hand_report):
    tmp_path, report, _ = hand_report
    assert 'Command: `the campaign`' in report     # kept from the report it rewrote
    assert '## Runs that miss a target (4 of 5)' in report
    assert '1 runs that miss only goal time / ideal <= 1.3' in report
    assert '| scenarios/world_0000.yaml ' not in report          # meets every target
    bad = _line_of(report, 'world_0001.yaml')
    assert '| standard-7-1 | 1001 |' in bad                      # scenario and seed
    for target, measured in [
            ('success: true final distance <= tol + 0.05 m', '0.620 m > 0.35 m'),
            ('success: no false detection', '1 onset(s) on normal ground at t = 12.34 s'),
            ('success: penetration <= 0.15 m', '0.210 m'),
            ('success: entered region detected within 2 s',
             'region 0 entered at 40.00 s, never detected'),
            ('SLAM final error <= 0.10 m', '0.460 m'),
            ('no duplicate landmarks', '2 (7 mapped for 5 true)'),
            ('run mean NEES <= 9.35', '11.70'),
            ('true final position inside the 95 % ellipse',
             'position NEES 30.10 > 5.99 (error 0.460 m, 95 % radius 0.200 m)'),
            ('no false claim', '"goal reached" 0.620 m from the goal by truth'),
            ('goal time / ideal <= 1.3', '1.62 (goal 220.0 s, ideal 200.0 s)')]:
        assert f'{target}: {measured}' in bad, (target, bad)
    assert 'ends with a certain goal claim' not in bad           # it claimed (falsely)
    assert bad.count('; ') == 9                                  # ten targets missed
    assert _line_of(report, 'world_0002.yaml').endswith(
        '| ends with a certain goal claim: goal reached, uncertain (95 % radius 0.34 m) |')
    assert _line_of(report, 'world_0003.yaml').endswith(
        '| ends with a certain goal claim: no progress for 120 s |')
    assert _line_of(report, 'world_0004.yaml').endswith(
        '| goal time / ideal <= 1.3: 1.45 (goal 290.0 s, ideal 200.0 s) |')
    # how many runs miss each target
    assert '| SLAM final error <= 0.10 m | >= 95 % of runs | **1** |' in report
    assert ('| ends with a certain goal claim | counted: uncertain / no progress | **2** |'
            in report)
    assert '| goal time / ideal <= 1.3 | mean <= 1.3 on standard worlds | **2** |' in report
    # the re-run command of the first listed run, with the campaign's --set
    assert (f'`python -m rover_bringup.headless --scenario '
            f'{tmp_path}/scenarios/world_0001.yaml --set simulator.substeps=9`') in report
    # the re-localised run apart: 1.65 with its detour, (330 - 50) s / 200 s = 1.40 without
    assert ('| scenarios/world_0002.yaml | standard-7-2 | 1002 | 1 | 50.0 s | 1.65 | 1.40 |'
            in report)
    # per-profile targets; the standard runs that succeeded without a detour: (1.1 + 1.45) / 2
    assert '| target | all | long | standard |' in report
    assert '| mean goal time / ideal <= 1.3 on standard worlds | yes | n/a | yes |' in report


def test_report_shows_the_success_the_filter_predicts_beside_the_measured(hand_report):
    _, report, _ = hand_report
    assert '## Predicted success (issue 17)' in report
    # means of predicted_success_probability: all (0.98 + 0.3 + 0.66 + 0.98) / 4 (one run has
    # none), long 0.66, standard (0.98 + 0.3 + 0.98) / 3; the truth: world 1 misses the goal
    lines = report.splitlines()
    assert any(ln.startswith('| all | 5 | 80.0 % | 99.0 % | 80.0 % | 73.00 % (4 runs) |')
               for ln in lines)
    assert any(ln.startswith('| long | 1 | 100.0 % | 97.0 % | 100.0 % | 66.00 % |')
               for ln in lines)
    assert any(ln.startswith('| standard | 4 | 75.0 % | 99.0 % | 75.0 % | 75.33 % (3 runs) |')
               for ln in lines)
    # the SLAM final error's column: the hand rows carry no prediction of it
    assert sum(ln.endswith('| n/a (not in these rows) |') for ln in lines) >= 3


def test_report_plots_exist_with_integer_count_axes(hand_report):
    tmp_path, report, kept = hand_report
    names = ['cdf_final_distance.png', 'cdf_penetration.png', 'cdf_slam_final_error.png',
             'nees.png', 'goal_time_ratio.png']
    for name in names:
        assert (tmp_path / name).stat().st_size > 1000 and f'![{name}]({name})' in report
    assert 'goal_time_hist.png' not in report
    figs = dict(zip(names, kept))
    slam = figs['cdf_slam_final_error.png'].axes[0]
    assert [tuple(line.get_xdata()) for line in slam.lines[1:2]] == [(0.10, 0.10)]   # target
    ratio = figs['goal_time_ratio.png'].axes[0]
    assert ratio.get_ylabel() == 'runs' and 'ideal' in ratio.get_xlabel()
    assert tuple(ratio.lines[0].get_xdata()) == (1.3, 1.3)
    assert {'3 runs without a detour', '1 re-localised runs, re-localising time taken out'} <= {
        t.get_text() for t in ratio.get_legend().get_texts()}
    nees = figs['nees.png'].axes[0]
    for axis_ticks in (ratio.get_yticks(), nees.get_xticks()):
        assert len(axis_ticks) >= 2 and all(float(v).is_integer() for v in axis_ticks)
