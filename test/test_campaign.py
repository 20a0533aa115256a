"""Campaigns: identical rows whatever the engine or jobs; random worlds meet the targets.

Rows are identical whatever the engine or the number of jobs; a fixed-seed campaign on random
worlds meets the autonomy targets (judged on the true state).
"""
from __future__ import annotations

import dataclasses
import json
from pathlib import Path

import pytest

from rover_bringup import campaign, worlds

CONFIG = Path(__file__).resolve().parent.parent / 'src' / 'rover_bringup' / 'config'
PARAMS = str(CONFIG / 'params.yaml')

CAMPAIGN_WORLDS = 24   # both ranges, alternating
CAMPAIGN_SEED = 2026


@pytest.fixture(scope='module')
def short_tasks(tmp_path_factory):
    """Four generated worlds cut to 25 s, so that each engine runs them quickly."""
    d = tmp_path_factory.mktemp('short')
    tasks = []
    for i in range(4):
        prof = worlds.profile_for(i, 'mixed')
        w = dataclasses.replace(worlds.generate_world(9, i, prof), duration_s=25.0)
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


def test_cli_writes_scenarios_rows_report_and_reruns(tmp_path, capsys):
    out = tmp_path / 'c'
    assert campaign.main(['--n', '2', '--seed', '4', '--jobs', '1', '--out', str(out),
                          '--set', 'simulator.substeps=9']) == 0
    err = capsys.readouterr().err
    assert 'campaign' in err and '2/2' in err                    # the progress bar
    rows = [json.loads(line) for line in (out / 'results.jsonl').read_text().splitlines()]
    assert [r['index'] for r in rows] == [0, 1]
    files = sorted(p.name for p in (out / 'scenarios').iterdir())
    assert files == ['world_0000.yaml', 'world_0001.yaml']
    report = (out / 'report.md').read_text()
    assert '| all | 2 |' in report and 'cdf_final_distance.png' in report
    assert (out / 'cdf_penetration.png').stat().st_size > 1000
    # --scenarios re-runs the written worlds and gives the same rows
    again = tmp_path / 'again'
    assert campaign.main(['--scenarios', str(out / 'scenarios'), '--jobs', '1', '--no-progress',
                          '--out', str(again)]) == 0
    rows2 = [json.loads(line) for line in (again / 'results.jsonl').read_text().splitlines()]
    strip = ('worlds',)
    assert ([{k: v for k, v in r.items() if k not in strip} for r in rows]
            == [{k: v for k, v in r.items() if k not in strip} for r in rows2])


@pytest.mark.parametrize('argv, message', [
    (['--n', '0'], '--n must be > 0'),
    (['--n', '2', '--set', 'ekf_slam.nope=1'], 'unknown parameter'),
    (['--n', '2', '--profile', 'nope'], 'unknown profile'),
    (['--n', '2', '--scheduler', 'tcp://127.0.0.1:1'], '--scheduler needs --engine dask'),
])
def test_cli_errors_are_one_line(tmp_path, capsys, argv, message):
    assert campaign.main([*argv, '--no-progress', '--out', str(tmp_path / 'x')]) == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith('campaign: error:') and message in err and '\n' not in err


def test_scenarios_dir_errors_name_the_file(tmp_path, capsys):
    (tmp_path / 'bad.yaml').write_text('scenario: [1, 2')
    assert campaign.main(['--scenarios', str(tmp_path), '--out', str(tmp_path / 'o')]) == 2
    assert 'bad.yaml' in capsys.readouterr().err


@pytest.fixture(scope='module')
def fixed_campaign(tmp_path_factory):
    out = tmp_path_factory.mktemp('campaign')
    assert campaign.main(['--n', str(CAMPAIGN_WORLDS), '--seed', str(CAMPAIGN_SEED), '--jobs', '2',
                          '--no-progress', '--out', str(out)]) == 0
    rows = [json.loads(line) for line in (out / 'results.jsonl').read_text().splitlines()]
    return campaign.aggregate(rows), rows


def test_fixed_seed_campaign_succeeds_by_truth(fixed_campaign):
    agg, rows = fixed_campaign
    failed = [(r['world_file'], [k for k, ok in r['success_checks'].items() if not ok])
              for r in rows if not r['success']]
    assert agg['success'] >= 0.95, failed
    assert agg['false_detections'] == 0
    assert agg['max_penetration_m'] <= 0.15


def test_fixed_seed_campaign_slam_is_consistent_without_duplicates(fixed_campaign):
    agg, rows = fixed_campaign
    assert agg['nees_in_band'], (agg['nees_mean'], agg['nees_band_95'])
    assert agg['no_duplicates'] == 1.0, [(r['world_file'], r['duplicate_landmarks']) for r in rows]
