"""Every YAML file is read strictly and bounded; every error a file reaches is one short line.

The loader (rover_bag.strict_yaml) refuses anchors and aliases, merge keys, duplicate keys,
deep nesting and oversized documents; scenario, params, profiles, bag metadata (see
test_bag_hostile) and ``--set`` values all go through it. A file's content cannot make an
error message longer than strict_yaml.MAX_MESSAGE_CHARS.
"""

from __future__ import annotations

import tracemalloc
from pathlib import Path

import pytest
from support.hostile import laughs

from rover_bag import strict_yaml
from rover_bag.strict_yaml import MAX_MESSAGE_CHARS, StrictYamlError, brief, load, one_line
from rover_bringup.config import RunError, default_config_path, parse_overrides
from rover_bringup.profiles import load_profiles
from rover_common.params import ParamError, load_params_file, resolve
from rover_common.scenario import ScenarioError, load_scenario

SCENARIO = default_config_path('scenario_paper.yaml')
PARAMS = default_config_path('params.yaml')


def _peak_mib(action: object) -> float:
    tracemalloc.start()
    try:
        action()  # type: ignore[operator]
    finally:
        _, peak = tracemalloc.get_traced_memory()
        tracemalloc.stop()
    return peak / 2**20


def test_loader_refuses_what_expands_or_is_ambiguous() -> None:
    cases = {
        'a: &x 1\nb: *x\n': '1:4: anchor &x is not allowed',
        'b: *x\n': '1:4: alias *x is not allowed',
        'a: 1\nb: 2\na: 3\n': "3:1: duplicate key 'a' (first at line 1)",
        'base: {x: 1}\nc:\n  <<: {x: 2}\n': '3:3: merge keys (<<) are not allowed',
        'x: !!python/object/apply:os.system [ls]\n': 'could not determine a constructor',
        '[' * 100 + ']' * 100: 'nested deeper than 64 levels',
        'a: 1\n---\nb: 2\n': 'expected a single document in the stream, but found another',
    }
    for text, expected in cases.items():
        with pytest.raises(StrictYamlError) as info:
            load(text, source='f.yaml')
        assert str(info.value).startswith('f.yaml:') and expected in str(info.value), text
    # plain data still loads as PyYAML's safe loader loads it
    assert load('a: [1, 2.5, x]\nb: {c: null}\nd: 1e3\ne: !!str 5\n') == {
        'a': [1, 2.5, 'x'], 'b': {'c': None}, 'd': '1e3', 'e': '5'}
    assert load('') is None


def test_size_limit_is_checked_before_parsing(tmp_path: Path) -> None:
    with pytest.raises(StrictYamlError, match='document of 101 bytes is over the limit of 100'):
        load('x' * 101, max_bytes=100)
    p = tmp_path / 'big.yaml'
    p.write_text('a: ' + 'x' * 200 + '\n')
    with pytest.raises(StrictYamlError, match=f'{p}: file is over the limit of 100 bytes'):
        strict_yaml.load_file(p, max_bytes=100)


def test_messages_are_one_bounded_line() -> None:
    assert one_line('a\n  b\tc') == 'a b c'
    huge = one_line('x' * 10**7)
    assert len(huge) <= MAX_MESSAGE_CHARS and huge.endswith(' ...')
    assert brief(list(range(10**6))) == '[0, 1, 2, ... (1000000 items)]'
    assert brief('short') == "'short'"


def test_scenario_billion_laughs_is_refused_in_bounded_memory(tmp_path: Path) -> None:
    p = tmp_path / 'laughs.yaml'
    p.write_text('scenario:\n' + laughs('landmarks', '  '))
    errors: list[str] = []

    def read() -> None:
        with pytest.raises(ScenarioError) as info:
            load_scenario(p)
        errors.append(str(info.value))

    assert _peak_mib(read) < 1.0  # a permissive loader needs gigabytes
    assert errors[0] == (f'{p}:2:7: scenario file is not valid YAML: anchor &a0 is not allowed '
                         f'(anchors and aliases are refused)')


def test_params_billion_laughs_is_refused(tmp_path: Path) -> None:
    p = tmp_path / 'params.yaml'
    p.write_text('simulator:\n  ros__parameters:\n' + laughs('landmarks', '    '))
    with pytest.raises(ParamError, match=rf'{p}:3:9: params file is not valid YAML: anchor'):
        load_params_file(p)


def test_duplicate_keys_are_refused_in_scenario_params_and_profiles(tmp_path: Path) -> None:
    text = SCENARIO.read_text()
    sc = tmp_path / 'dup_scenario.yaml'
    sc.write_text(text.replace('scenario:\n', 'scenario:\n  duration_s: 10.0\n', 1)
                  + '  duration_s: 20.0\n')
    with pytest.raises(ScenarioError, match=r"dup_scenario.yaml:\d+:3: scenario file is not "
                                            r"valid YAML: duplicate key 'duration_s' \(first at "
                                            r"line \d+\)"):
        load_scenario(sc)
    pa = tmp_path / 'dup_params.yaml'
    pa.write_text('simulator:\n  ros__parameters:\n    dt_s: 0.1\n    dt_s: 0.2\n')
    with pytest.raises(ParamError, match=r"dup_params.yaml:4:5: .*duplicate key 'dt_s'"):
        load_params_file(pa)
    pr = tmp_path / 'profiles.yaml'
    pr.write_text('fast: {simulator: {dt_s: 0.1}}\nfast: {simulator: {dt_s: 0.2}}\n')
    with pytest.raises(RunError, match=r"profiles.yaml:2:1: not valid YAML \(duplicate key"):
        load_profiles(pr)


def test_oversized_files_are_refused(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(strict_yaml, 'MAX_DOCUMENT_BYTES', 1000)
    big = tmp_path / 'big.yaml'
    big.write_text(SCENARIO.read_text() + '#' * 1000 + '\n')
    with pytest.raises(ScenarioError, match='big.yaml: scenario file is not valid YAML: file is '
                                            'over the limit of 1000 bytes'):
        load_scenario(big)
    with pytest.raises(ParamError, match='over the limit of 1000 bytes'):
        load_params_file(big)


def test_set_values_use_the_strict_loader() -> None:
    assert parse_overrides(['simulator.dt_s=0.05', 'x.y=1e3']) == {
        'simulator': {'dt_s': 0.05}, 'x': {'y': 1000.0}}
    with pytest.raises(RunError, match=r'value is not valid YAML \(alias \*a is not allowed'):
        parse_overrides(['simulator.dt_s=*a'])
    with pytest.raises(RunError, match='duplicate key'):
        parse_overrides(['simulator.mass_kg={a: 1, a: 2}'])


def test_a_huge_value_gives_a_short_error(tmp_path: Path) -> None:
    # No aliases needed: a long inline list where numbers are expected. The error used to
    # repeat the value whole (722 MB for `landmarks: *a8`).
    p = tmp_path / 'long.yaml'
    items = ', '.join(['abc'] * 20_000)
    p.write_text(_scenario_with(SCENARIO.read_text(), 'goal', f'[{items}]'))
    with pytest.raises(ScenarioError) as info:
        load_scenario(p)
    msg = str(info.value)
    assert len(msg) <= MAX_MESSAGE_CHARS and '\n' not in msg and str(p) in msg
    assert 'goal must be a list of 2 numbers' in msg
    with pytest.raises(ParamError) as pinfo:
        resolve(_specs(), {'landmarks': ['abc'] * 200_000})
    assert len(str(pinfo.value)) <= MAX_MESSAGE_CHARS
    assert '(200000 items)' in str(pinfo.value)


def _scenario_with(text: str, key: str, value: str) -> str:
    out = []
    for line in text.splitlines():
        if line.startswith(f'  {key}:'):
            line = f'  {key}: {value}'
        out.append(line)
    return '\n'.join(out) + '\n'


def _specs() -> list:
    from rover_common.params import ParamSpec
    return [ParamSpec(name='landmarks', default=[0.0, 0.0], description='test')]


def test_dump_writes_what_load_reads_even_with_shared_objects() -> None:
    shared = {'sec': 1, 'nsec': 2}
    doc = {'deadline': shared, 'lifespan': shared, 'list': [shared, shared]}
    import yaml
    assert '&id001' in yaml.safe_dump(doc)  # PyYAML writes an anchor, which load refuses
    text = strict_yaml.dump(doc, sort_keys=False)
    assert '&' not in text and load(text) == doc
