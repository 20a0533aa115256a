"""The strict YAML loader's two parsers (libyaml and pure Python) read every document alike.

rover_bag.strict_yaml parses with libyaml when PyYAML has it (``HAVE_LIBYAML``) and falls
back to its pure-Python loader otherwise, or where libyaml would read a document otherwise
(a syntax error, a tab, an explicit tag). Both must give the same data, or the same
exception with the same one-line message, on every document: the repo's own YAML files, a
dense scenario, and crafted documents for every refusal (anchors, aliases, merge keys,
duplicate keys, tags, depth, a second document) and for common syntax errors.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

import pytest
from support.hostile import bag_dir, laughs
from support.processes import dense_scenario

from rover_bag import strict_yaml
from rover_bringup.config import default_config_path
from rover_common.scenario import load_scenario

needs_libyaml = pytest.mark.skipif(not strict_yaml.HAVE_LIBYAML,
                                   reason='PyYAML without libyaml: only the pure loader')

CONFIGS = ('params.yaml', 'profiles.yaml', 'scenario_paper.yaml', 'scenario_two_regions.yaml')

DOCUMENTS: dict[str, str] = {
    # accepted: the scalar types of YAML 1.1 as PyYAML resolves them, and the structures
    'scalars': ('i: [0, -17, 0o17, 017, 0x1F, 0b101, 1_000, 1:30, +5]\n'
                'f: [1.5, -2.5e3, 1e3, .inf, -.Inf, .NaN, 1:30.5, 6.02E+23]\n'
                'b: [yes, No, on, OFF, true, False]\n'
                'n: [~, null, Null, ]\n'
                's: [abc, "q\\x41\\u00e9\\n", \'it\'\'s\', "", 2001-12-14x, 0.1.2]\n'),
    'timestamps and binary (PyYAML constructor)': (
        't: 2001-12-14\nu: 2001-12-14t21:59:43.10-05:00\nv: !!binary aGVsbG8=\n'),
    'block styles': ('lit: |\n  line one\n  line two\nfold: >-\n  folded\n  text\n'
                     'plain: multi\n  line plain\nlist:\n- a\n- - b\n  - c\n- d: e\n  f: g\n'),
    'flow styles': '{a: [1, {b: c}], "d": [], e: {}, f: [http://x:8080/p, a:b]}\n',
    'complex hashable key': '? a\n: 1\n? 2.5\n: 2\n',
    'unicode and a byte-order mark': '\ufeffname: "r\u00f6ver \U0001F680"\nk\u00e9y: v\u00e0l\n',
    'empty': '',
    'comments only': '# nothing\n# here\n',
    'explicit document': '%YAML 1.1\n---\na: 1\n...\n',
    'only a scalar': 'just text\n',
    'tags (pure loader)': 'a: !!str 5\nb: !!float 1\nc: !!set {x, y}\nd: !!omap [{k: v}]\n',
    'value key': '=: 1\n',
    'depth 64': '[' * 63 + '1' + ']' * 63,
    'quoted question mark in flow': '["a?b", \'c?\']\n',
    'question mark in block': 'a?: b?c\n',
    # refused by the strict loader
    'anchor': 'a: &x 1\nb: *x\n',
    'anchor on a list': 'a: &x [1, 2]\n',
    'anchor in a flow list': 'a: [1, &x 2]\n',
    'alias alone': 'b: *x\n',
    'alias in a key': '*x : 1\n',
    'anchor deep in the document': 'a:\n  b:\n    - 1\n    - {c: &deep 3}\n',
    'billion laughs': laughs(),
    'merge key': 'base: {x: 1}\nc:\n  <<: {x: 2}\n',
    'duplicate key': 'a: 1\nb: 2\na: 3\n',
    'duplicate key, nested flow': 'a: {b: 1, c: {d: 1, d: 2}}\n',
    'duplicate key, 1 and 1.0': '1: a\n1.0: b\n',
    'duplicate key, true and 1': 'true: a\n1: b\n',
    'duplicate NaN key': '.nan: a\n.nan: b\n',
    'unhashable key': '? [1, 2]\n: x\n',
    'unhashable flow key': '{[1]: 2}\n',
    'python tag': 'x: !!python/object/apply:os.system [ls]\n',
    'unknown local tag': 'x: !mytag 1\n',
    'bad tagged int': 'x: !!int abc\n',
    'bad tagged bool': 'x: [!!bool maybe]\n',
    'bad timestamp': 'x: 2001-13-45\n',
    'too deep (lists)': '[' * 100 + ']' * 100,
    'too deep (a scalar at 65)': '[' * 64 + '1' + ']' * 64,
    'too deep (block)': ''.join(f'{"  " * i}k{i}:\n' for i in range(70)) + '  ' * 70 + 'x\n',
    'two documents': 'a: 1\n---\nb: 2\n',
    'two documents, alias in the second': 'a: 1\n---\nb: *x\n',
    'two documents after an end marker': 'a: 1\n...\nb: 2\n',
    # syntax errors: libyaml words them otherwise, so the pure loader does
    'mapping value in a plain scalar': 'a: b: c\n',
    'unclosed flow list': 'a: [1, 2\n',
    'unclosed quote': 'a: "abc\n',
    'bad indentation': 'a:\n  b: 1\n c: 2\n',
    'tab indentation': 'a:\n\tb: 1\n',
    'tab in a plain scalar': 'a: 1\t2\n',
    'control character': 'a: b\x07\n',
    'bad escape': 'a: "\\q"\n',
    'question mark in a flow plain scalar': '[a?b, c]\n',
    'byte-order mark inside': 'a: 1\n\ufeffb: 2\n',
    'bad directive': '%YAML 2.0\n---\na: 1\n',
    'missing colon': '? a\n? b\nc\n',
    'block sequence in a mapping': 'a: 1\n- b\n',
}


def _read(text: str | bytes, fast: bool, monkeypatch: pytest.MonkeyPatch) -> tuple[Any, ...]:
    monkeypatch.setattr(strict_yaml, 'HAVE_LIBYAML', fast)
    try:
        data = strict_yaml.load(text, source='doc.yaml')
    except Exception as exc:  # noqa: BLE001 - the outcome is compared, whatever it is
        return ('error', type(exc), str(exc))
    return ('data', repr(data))  # repr: NaN == NaN, 1 != 1.0 != True, key order


def _same(text: str | bytes, monkeypatch: pytest.MonkeyPatch) -> tuple[Any, ...]:
    fast, pure = _read(text, True, monkeypatch), _read(text, False, monkeypatch)
    assert fast == pure
    return fast


@needs_libyaml
@pytest.mark.parametrize('name', sorted(DOCUMENTS))
def test_both_parsers_give_the_same_data_or_the_same_error(
        name: str, monkeypatch: pytest.MonkeyPatch) -> None:
    outcome = _same(DOCUMENTS[name], monkeypatch)
    if outcome[0] == 'error':  # every refusal is the strict loader's one line
        assert outcome[1] is strict_yaml.StrictYamlError and outcome[2].startswith('doc.yaml')
        assert '\n' not in outcome[2] and len(outcome[2]) <= strict_yaml.MAX_MESSAGE_CHARS


@needs_libyaml
@pytest.mark.parametrize('name', CONFIGS)
def test_both_parsers_read_the_repo_files_alike(name: str,
                                               monkeypatch: pytest.MonkeyPatch) -> None:
    assert _same(default_config_path(name).read_bytes(), monkeypatch)[0] == 'data'


@needs_libyaml
def test_both_parsers_read_a_dense_scenario_and_bag_metadata_alike(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    scenario = dense_scenario(tmp_path / 'dense.yaml', 300, 1.8).read_text()
    assert _same(scenario, monkeypatch)[0] == 'data'
    metadata = (bag_dir(tmp_path / 'bag') / 'metadata.yaml').read_text()
    outcome = _same(metadata, monkeypatch)
    assert outcome[0] == 'data' and 'offered_qos_profiles' in outcome[1]
    # and the first error of a long document is found at the same place
    assert _same(scenario + 'scenario: again\n', monkeypatch)[2].startswith(
        "doc.yaml:9:1: duplicate key 'scenario' (first at line 1)")


def test_the_refusals_keep_their_words() -> None:
    # keeps DOCUMENTS honest: these are refusals, with the words test_strict_yaml checks
    words = {'anchor': 'anchor &x is not allowed', 'alias alone': 'alias *x is not allowed',
             'merge key': 'merge keys (<<) are not allowed', 'duplicate key': 'duplicate key',
             'too deep (a scalar at 65)': 'nested deeper than 64 levels',
             'two documents': 'expected a single document in the stream, but found another',
             'bad tagged int': "bad !!int value 'abc'"}
    for name, expected in words.items():
        with pytest.raises(strict_yaml.StrictYamlError, match=re.escape(expected)):
            strict_yaml.load(DOCUMENTS[name])


@needs_libyaml
def test_libyaml_reads_plain_documents_and_the_pure_loader_words_syntax_errors(
        monkeypatch: pytest.MonkeyPatch) -> None:
    made: list[str] = []
    pure = strict_yaml._StrictLoader

    class Counting(pure):  # type: ignore[misc, valid-type]
        def __init__(self, stream: str) -> None:
            made.append(stream)
            super().__init__(stream)

    monkeypatch.setattr(strict_yaml, '_StrictLoader', Counting)
    for name in ('scalars', 'flow styles', 'anchor', 'billion laughs', 'duplicate key',
                 'too deep (lists)', 'two documents'):
        _read(DOCUMENTS[name], True, monkeypatch)
    _read(default_config_path('params.yaml').read_text(), True, monkeypatch)
    assert made == []  # libyaml read (or refused) them all
    _read(DOCUMENTS['mapping value in a plain scalar'], True, monkeypatch)
    _read(DOCUMENTS['tags (pure loader)'], True, monkeypatch)
    assert len(made) == 2


def test_a_scenario_file_is_parsed_once_per_content(tmp_path: Path) -> None:
    # every stepper of a headless run reads the scenario: the same bytes are parsed once
    path = dense_scenario(tmp_path / 'dense.yaml', 20, 1.8)
    first = load_scenario(path)
    assert load_scenario(path) is first
    assert load_scenario(dense_scenario(tmp_path / 'copy.yaml', 20, 1.8)) is first
    changed = dense_scenario(path, 20, 2.5)  # same size, new content: parsed again
    assert load_scenario(changed).duration_s == 2.5 and load_scenario(path) is not first
