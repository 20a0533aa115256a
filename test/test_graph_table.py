"""One graph table: no module but ``rover_common/graph.py`` spells a topic name, and it is sound.

The literal check parses every ``.py`` under ``src/`` and looks at string constants only
(docstrings and comments may name topics). A constant fails when it equals a topic name of
the table, relative (``'rover/odometry'``) or absolute (``'/slam/pose'``), or starts with one
followed by a character that cannot continue a name (``'/slam/pose:=...'``,
``'/observer/rough_terrain.vector.x'``).
"""
from __future__ import annotations

import ast
import re
from pathlib import Path

import pytest

from rover_common import graph, messages

ROOT = Path(__file__).resolve().parent.parent
SRC = ROOT / 'src'
TABLE = SRC / 'rover_common' / 'rover_common' / 'graph.py'
README = ROOT / 'README.md'


def _docstring_ids(tree: ast.AST) -> set[int]:
    """Return the ids of the docstring constants of a module, its classes and functions."""
    ids = set()
    for node in ast.walk(tree):
        if isinstance(node, (ast.Module, ast.ClassDef, ast.FunctionDef, ast.AsyncFunctionDef)):
            body = node.body
            if body and isinstance(body[0], ast.Expr) and isinstance(body[0].value, ast.Constant) \
                    and isinstance(body[0].value.value, str):
                ids.add(id(body[0].value))
    return ids


def _spells_topic(text: str, names: set[str]) -> str | None:
    """Return the topic name ``text`` spells, or None."""
    bare = text[1:] if text.startswith('/') else text
    for name in names:
        # a name of two or more segments anywhere as a path: '/rover1/slam/pose',
        # 'rover/odometry:=/wheel/odom' (not in prose: 'rover/odometry is the input')
        if '/' in name and re.search(rf'(^|/){re.escape(name)}($|[:/.])', text):
            return name
        if bare == name:
            return name
        after = bare[len(name):len(name) + 1]
        if text.startswith('/') and bare.startswith(name) \
                and not (after.isalnum() or after == '_'):
            return name  # '/slam/pose:=...', '/observer/rough_terrain.vector.x'
    return None


def topic_literals(path: Path) -> list[tuple[int, str]]:
    """(line, constant) of every string constant in ``path`` that spells a topic name.

    A bare constant that is also a topic key (``'clock'``: key, QoS kind and relative name
    at once) is read as the key.
    """
    names = {t.name for t in graph.TOPICS.values()}
    tree = ast.parse(path.read_text(), filename=str(path))
    skip = _docstring_ids(tree)
    found = []
    for node in ast.walk(tree):
        if isinstance(node, ast.Constant) and isinstance(node.value, str) \
                and id(node) not in skip and node.value not in graph.TOPICS \
                and _spells_topic(node.value, names):
            found.append((node.lineno, node.value))
    return found


def _offenders(paths: list[Path]) -> list[str]:
    out = []
    for path in paths:
        out += [f'{path.relative_to(ROOT)}:{line}: {text!r}'
                for line, text in topic_literals(path)]
    return out


def _sources() -> list[Path]:
    """Every module of src/ (but the table, and rover_bag) and bench/.

    rover_bag is a generic bag library that imports no rover package: its one topic name is
    ROS's ``/clock``, the default of an option (``PlayOptions.clock_topic``).
    """
    found = [p for p in sorted(SRC.rglob('*.py'))
             if p != TABLE and not {'build', 'rover_bag'} & set(p.relative_to(SRC).parts)]
    return found + sorted((ROOT / 'bench').glob('*.py'))




def test_literal_scan_finds_what_it_must() -> None:
    names = {t.name for t in graph.TOPICS.values()}
    assert _spells_topic('rover/odometry', names) == 'rover/odometry'
    assert _spells_topic('/slam/pose', names) == 'slam/pose'
    assert _spells_topic('viz/map', names) == 'viz/map'
    assert _spells_topic('/clock:=clock', names) == 'clock'
    assert _spells_topic('/slam/pose/extra', names) == 'slam/pose'
    assert _spells_topic('/observer/rough_terrain.vector.x', names) == 'observer/rough_terrain'
    assert _spells_topic('slam/poses', names) is None
    assert _spells_topic('clock_mode', names) is None
    assert _spells_topic('rover/odometry is the input', names) is None
    assert _spells_topic('rover/odometry:=/wheel/odom', names) == 'rover/odometry'
    assert _spells_topic('/rover1/slam/pose', names) == 'slam/pose'


def test_only_the_table_spells_topic_names() -> None:
    offenders = _offenders(list(_sources()))
    assert not offenders, ('topic names spelled outside rover_common/graph.py (use '
                           'graph.topic(key).name / .default_name):\n' + '\n'.join(offenders))


def test_every_node_input_has_a_publisher() -> None:
    for entry in [*graph.NODES.values(), *graph.TOOLS.values()]:
        for key in entry.inputs:
            assert graph.publishers_of(key), f'{entry.name} reads {key}, which no node publishes'
    for key in graph.MONITOR_INPUTS:
        assert graph.publishers_of(key), f'the monitor reads {key}, which no node publishes'


def test_every_topic_key_and_name_is_unique_and_relative() -> None:
    names = [t.name for t in graph.TOPICS.values()]
    assert len(set(names)) == len(names)
    for key, t in graph.TOPICS.items():
        assert t.key == key and not t.name.startswith('/') and t.qos in ('step', 'clock', 'ready')
        assert graph.topic_by_name(t.default_name) is t


def test_every_topic_has_a_codec() -> None:
    if not messages.CODECS:
        pytest.skip('messages.CODECS is not filled in yet')
    for key, t in graph.TOPICS.items():
        if t.qos == 'ready' or t.type.startswith('visualization_msgs/'):
            continue  # the barrier's strings and the viewers' markers are not step values
        assert key in messages.CODECS, f'topic {key} ({t.type}) has no codec'


def test_every_array_limit_is_a_parameter_of_each_reader() -> None:
    for key, t in graph.TOPICS.items():
        if t.array_limit is None:
            continue
        readers = graph.readers_of(key)
        assert readers, f'{key} has an array limit but no reader'
        for name in readers:
            entry = graph.node(name)
            assert t.array_limit in {s.name for s in entry.param_specs()}, (
                f'{name} reads {key} but has no parameter {t.array_limit} (its array limit)')


def _readme_topic_rows() -> tuple[list[str], list[list[str]]]:
    """Return the header and the rows of the README's topic table (the first under Topics)."""
    section = README.read_text().split('\n## Topics\n', 1)[1].split('\n## ', 1)[0]
    lines = [line for line in section.splitlines() if line.startswith('|')]
    cells = [[c.strip() for c in line.strip('|').split(' | ')] for line in lines]
    assert len(cells) >= 2 and set(''.join(lines[1].split('|'))) == {'-'}, (
        'the README topic table needs a header row, then |---|')
    return cells[0], cells[2:]


def test_readme_topic_table_lists_every_recorded_topic() -> None:
    header, rows = _readme_topic_rows()
    assert header[:3] == ['topic', 'type', 'frame']
    assert all(len(row) == len(header) for row in rows), 'a README topic row has missing cells'
    types = {name.strip('`'): row[1] for row in rows for name in row[0].split(', ')}
    for name, ros_type in graph.topics_of_type().items():
        if name.startswith('/viz/'):
            continue  # the viewers' marker topics are described with the markers node
        assert name in types, f'topic {name} missing from the README topic table'
        assert types[name] == ros_type.replace('/msg/', '/'), f'{name}: README type is wrong'
