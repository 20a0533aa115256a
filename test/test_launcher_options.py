"""Launcher and runner options reach the nodes, and bad options fail cleanly (review findings)."""
from __future__ import annotations

import glob
import os
import tempfile
from pathlib import Path

import pytest
import yaml

from rover_bringup import headless
from rover_bringup.config import RunError, default_config_path, parse_overrides, resolve_all
from rover_bringup.launcher import LaunchConfig, launch

PARAMS = default_config_path('params.yaml')
SCENARIO = default_config_path('scenario_paper.yaml')


def short_scenario(tmp_path: Path, duration_s: float) -> Path:
    doc = yaml.safe_load(SCENARIO.read_text())
    doc['scenario']['duration_s'] = duration_s
    p = tmp_path / 'short.yaml'
    p.write_text(yaml.safe_dump(doc))
    return p


def test_overrides_parse_yaml_errors_and_exponents() -> None:
    with pytest.raises(RunError, match='not valid YAML'):
        parse_overrides(['simulator.seed=[1'])
    assert parse_overrides(['simulator.command_timeout_s=1e3']) == {
        'simulator': {'command_timeout_s': 1000.0}
    }


def test_scenario_controlled_parameter_cannot_be_overridden_silently(capsys) -> None:
    with pytest.raises(RunError, match='set by the scenario file'):
        resolve_all(PARAMS, SCENARIO, {'simulator': {'seed': 7}})
    assert headless.main(['--set', 'simulator.seed=7']) == 2
    assert 'set by the scenario file' in capsys.readouterr().err
    # without a scenario the same override is honoured
    assert resolve_all(PARAMS, None, {'simulator': {'seed': 7}})['simulator']['seed'] == 7


@pytest.mark.parametrize('processes', ['one', 'many'])
def test_clock_mode_and_overrides_reach_the_nodes(tmp_path: Path, processes: str) -> None:
    summary, rows = launch(
        LaunchConfig(
            params=str(PARAMS),
            scenario=str(short_scenario(tmp_path, 1.8)),
            processes=processes,
            clock='realtime',
            quiet=True,
            wall_timeout_s=60.0,
            overrides={'simulator': {'command_timeout_s': 5.0}},
        )
    )
    assert summary['graph']['simulator']['clock_mode'] == 'realtime'
    assert summary['graph']['end_reason'] == 'duration'
    assert len(rows) == 21  # steps 0..20 of a 1.8 s run
    # the launcher names its directory by its pid: other runs on the machine do not count
    left = glob.glob(os.path.join(tempfile.gettempdir(), f'rover_launch_{os.getpid()}_*'))
    assert not left, 'the launcher left its temporary directory behind'


def test_invalid_override_fails_before_any_process_starts(capsys) -> None:
    from rover_bringup import launcher
    rc = launcher.main(['--processes', 'many', '--quiet', '--set', 'potential_guidance.c_s=-1.0'])
    assert rc == 2
    assert 'c_s' in capsys.readouterr().err


def test_multi_process_recording_loses_nothing(tmp_path: Path) -> None:
    """The recorder subscribes once it sees a publisher and takes the transient-local history."""
    bag = tmp_path / 'many.mcap'
    summary, rows = launch(
        LaunchConfig(
            params=str(PARAMS),
            scenario=str(short_scenario(tmp_path, 9.0)),
            processes='many',
            record=str(bag),
            quiet=True,
            wall_timeout_s=120.0,
        )
    )
    rec = summary['recording']
    assert rec['lost'] == 0, rec['topics']
    assert all(c['recorded'] == len(rows) for c in rec['topics'].values()), rec['topics']


def test_the_launcher_ends_on_no_progress_on_the_step_the_headless_runner_does(tmp_path: Path):
    # the paper run goes 4.5 s at most without progress: with no_progress_s 3 s both end on
    # the same step (18.63 s), as 'no progress for 3 s', exit 8 (the monitor's RunEnd)
    over = {'simulator': {'no_progress_s': 3.0}}
    summary, rows = launch(LaunchConfig(params=str(PARAMS), scenario=str(SCENARIO),
                                        quiet=True, wall_timeout_s=120.0, overrides=over))
    g = summary['graph']
    assert (g['end_kind'], g['exit_code']) == ('no_progress', 8), g['end_reason']
    assert summary['end_reason'] == 'no progress for 3 s'
    out = tmp_path / 'h'
    assert headless.main(['--set', 'simulator.no_progress_s=3', '--no-progress',
                          '--out', str(out)]) == 8
    h = yaml.safe_load((tmp_path / 'h.summary.json').read_text())   # JSON is YAML
    assert (h['end_reason'], h['steps'], h['sim_time_s']) == (
        summary['end_reason'], summary['steps'], summary['sim_time_s'])
    assert len(rows) == h['steps']
