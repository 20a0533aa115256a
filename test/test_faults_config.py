"""Issue 9: configuration errors are clear errors.

Issue 9, config errors are errors: a scenario without start/goal/regions fails, defaults
that are used are printed, YAML errors are one `file:line:col: message` line, and every
file error names the file.
"""
from __future__ import annotations

from pathlib import Path

import pytest
import yaml

from rover_bringup import launcher
from rover_bringup.config import default_config_path
from rover_common.params import ParamError, load_params_file
from rover_common.scenario import ScenarioError, load_scenario

SCENARIO = default_config_path('scenario_paper.yaml')


def _scenario(tmp_path: Path, drop: str) -> Path:
    doc = yaml.safe_load(SCENARIO.read_text())
    del doc['scenario'][drop]
    p = tmp_path / f'no_{drop}.yaml'
    p.write_text(yaml.safe_dump(doc))
    return p


@pytest.mark.parametrize('key', ['start', 'goal', 'rough_regions', 'landmarks'])
def test_a_scenario_without_a_required_key_fails(tmp_path: Path, key: str) -> None:
    with pytest.raises(ScenarioError, match=f'no_{key}.yaml: scenario needs {key}'):
        load_scenario(_scenario(tmp_path, key))


def test_defaults_are_listed_and_printed(tmp_path: Path,
                                         capsys: pytest.CaptureFixture[str]) -> None:
    sc = load_scenario(_scenario(tmp_path, 'seed'))
    assert sc.seed == 0 and sc.defaults_used == ('seed=0',)
    assert load_scenario(SCENARIO).defaults_used == ()
    launcher.GraphRun(launcher.LaunchConfig(params=str(default_config_path('params.yaml')),
                                            scenario=str(tmp_path / 'no_seed.yaml')))
    assert 'defaults used: seed=0' in capsys.readouterr().err


def test_yaml_errors_are_one_line_with_file_line_and_column(tmp_path: Path) -> None:
    p = tmp_path / 'bad.yaml'
    p.write_text('scenario:\n  name: x\n  goal: [7.0, 4.0\n  seed: 1\n')
    with pytest.raises(ScenarioError) as info:
        load_scenario(p)
    msg = str(info.value)
    assert '\n' not in msg and msg.startswith(f'{p}:4:')  # PyYAML marks where it gave up
    assert 'not valid YAML' in msg
    q = tmp_path / 'bad_params.yaml'
    q.write_text('simulator:\n  ros__parameters:\n    mass_kg: [0.48\n')
    with pytest.raises(ParamError) as pinfo:
        load_params_file(q)
    assert '\n' not in str(pinfo.value) and str(pinfo.value).startswith(f'{q}:')


def test_undecodable_files_are_named(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    p = tmp_path / 'binary.yaml'
    p.write_bytes(b'scenario:\n  name: \xff\xfe\n')
    with pytest.raises(ScenarioError, match=r'binary.yaml: scenario file is not UTF-8'):
        load_scenario(p)
    with pytest.raises(ParamError, match=r'binary.yaml: params file is not UTF-8'):
        load_params_file(p)
    assert launcher.main(['--quiet', '--scenario', str(p)]) == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1 and 'binary.yaml' in err[0], err


def test_params_left_to_their_defaults_are_printed(tmp_path: Path,
                                                   capsys: pytest.CaptureFixture[str]) -> None:
    from rover_bringup.config import NODE_SPECS
    from rover_common.params import defaults_used
    params = default_config_path('params.yaml')
    # the shipped file sets everything
    assert defaults_used(load_params_file(params), NODE_SPECS) == []
    text = params.read_text().replace(
        '    mass_kg: 0.480                   # paper Table I\n', '', 1)
    p = tmp_path / 'params.yaml'
    p.write_text(text)
    assert defaults_used(load_params_file(p), NODE_SPECS) == ['simulator.mass_kg=0.48']
    launcher.GraphRun(launcher.LaunchConfig(params=str(p), scenario=str(SCENARIO)))
    assert 'defaults used: simulator.mass_kg=0.48' in capsys.readouterr().err
