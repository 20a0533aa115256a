"""Every limit is enforced: a run outside rover_common.limits is a one-line error, exit 2."""
from __future__ import annotations

import math
from pathlib import Path

import pytest

from rover_bringup.headless import main as headless
from rover_common import limits
from rover_common.limits import LimitError, check_run_length, check_world

CONFIG = Path(__file__).resolve().parent.parent / 'src' / 'rover_bringup' / 'config'


@pytest.mark.parametrize('dt, duration, message', [
    (1e-9, 10.0, 'dt_s must be in 0.001..1 s, got 1e-09'),
    (2.0, 10.0, 'dt_s must be in 0.001..1 s, got 2'),
    (0.09, 1e9, 'duration_s must be in (0, 3600] s, got 1e+09'),
    (0.001, 3600.0, 'duration_s / dt_s = 3600000 steps, more than 100000'),
])
def test_run_length_bounds(dt: float, duration: float, message: str) -> None:
    with pytest.raises(LimitError, match=None) as err:
        check_run_length(dt, duration)
    assert str(err.value) == message
    check_run_length(0.09, 400.0)  # the paper's run is inside


def test_world_bounds() -> None:
    check_world((1, 3, 0), (9, 1), [(0.0, 0.0)] * limits.MAX_LANDMARKS, [(2.0, 3.0, 0.5)])
    cases = [
        (((0, 0), (600, 0), [], []), 'the goal is 600 m from the start, more than 500 m'),
        (((0, 0), (1, 1), [(0, 2000)], []), 'a landmark at (0, 2000) m is beyond +-1000 m'),
        (((0, 0), (1, 1), [], [(0, 0, 200)]), 'a rough region of radius 200 m, more than 100 m'),
        (((0, 0), (1, 1), [(0, 0)] * (limits.MAX_LANDMARKS + 1), []),
         '20001 landmarks, more than 20000'),
        (((0, 0), (1, 1), [], [(0, 0, 1)] * 1001), '1001 rough regions, more than 1000'),
    ]
    for args, message in cases:
        with pytest.raises(LimitError) as err:
            check_world(*args)
        assert str(err.value) == message


def _scenario(tmp_path: Path, **keys: object) -> Path:
    base = {'start': '[1.0, 3.0, 0.0]', 'goal': '[9.0, 1.0]', 'rough_regions': '[]',
            'landmarks': '[[2.0, 2.0]]'}
    base.update({k: str(v) for k, v in keys.items()})
    p = tmp_path / 'scenario.yaml'
    p.write_text('scenario:\n' + ''.join(f'  {k}: {v}\n' for k, v in base.items()))
    return p


@pytest.mark.parametrize('keys, sets, message', [
    ({'duration_s': '1000000000.0'}, [], 'duration_s must be in (0, 3600] s'),
    ({'goal': '[900.0, 1.0]'}, [], 'the goal is 899.002 m from the start'),
    ({}, ['simulator.dt_s=1.0e-9'], 'dt_s must be in 0.001..1 s'),
    ({'landmarks': '[' + ', '.join(['[1.0, 1.0]'] * 20001) + ']'}, [],
     '20001 landmarks, more than 20000'),
])
def test_headless_refuses_out_of_bounds_runs_in_one_line(
        tmp_path: Path, capsys: pytest.CaptureFixture[str], keys: dict[str, str],
        sets: list[str], message: str) -> None:
    args = ['--scenario', str(_scenario(tmp_path, **keys))]
    for s in sets:
        args += ['--set', s]
    assert headless(args) == 2
    err = capsys.readouterr().err.strip()
    assert message in err and '\n' not in err and len(err) < 400, err


def test_the_paper_world_is_inside() -> None:
    from rover_common.scenario import load_scenario
    s = load_scenario(CONFIG / 'scenario_paper.yaml')
    assert s.duration_s <= limits.MAX_DURATION_S
    assert math.hypot(s.goal[0] - s.start[0], s.goal[1] - s.start[1]) < 500
