"""Every test has one kind (core, ros or process): support/kinds.py names every test module.

The tables are checked against the test files themselves (read with ``ast``, whatever this
run collected), and the markers against the tests this run collected.
"""
from __future__ import annotations

import ast
from functools import cache
from pathlib import Path

import pytest

from support import kinds, schedule

TEST_DIR = Path(__file__).resolve().parent


@cache
def _modules() -> dict[str, ast.Module]:
    return {p.name: ast.parse(p.read_text(), filename=str(p))
            for p in sorted(TEST_DIR.glob('test_*.py'))}


def _tests(tree: ast.Module) -> dict[str, list[str]]:
    """Test functions of a module -> the names of their arguments (fixtures, parameters)."""
    return {node.name: [a.arg for a in node.args.args]
            for node in tree.body
            if isinstance(node, (ast.FunctionDef, ast.AsyncFunctionDef))
            and node.name.startswith('test')}


def test_every_test_module_has_exactly_one_kind() -> None:
    modules = _modules()
    missing = sorted(set(modules) - set(kinds.MODULES))
    assert not missing, f'add these test modules to MODULES in test/support/kinds.py: {missing}'
    gone = sorted(set(kinds.MODULES) - set(modules))
    assert not gone, f'MODULES in test/support/kinds.py names modules that are gone: {gone}'
    assert {m: k for m, k in kinds.MODULES.items() if k not in kinds.KINDS} == {}


def test_the_tables_name_only_tests_that_exist() -> None:
    tests = {f'{m}::{t}' for m, tree in _modules().items() for t in _tests(tree)}
    assert sorted(set(kinds.TESTS) - tests) == [], 'kinds.TESTS names tests that are gone'
    assert sorted(kinds.SLOW - tests) == [], 'kinds.SLOW names tests that are gone'
    assert {t: k for t, k in kinds.TESTS.items() if k not in kinds.KINDS} == {}
    same = [t for t, k in kinds.TESTS.items() if k == kinds.MODULES[t.split('::')[0]]]
    assert same == [], 'kinds.TESTS repeats the kind of their module'


def test_a_test_is_at_least_of_its_fixtures_kind() -> None:
    rank = {k: i for i, k in enumerate(kinds.KINDS)}
    low = [(f'{m}::{t}', f, kinds.kind_of(m, t))
           for m, tree in _modules().items() for t, args in _tests(tree).items()
           for f in args
           if f in kinds.FIXTURES and rank[kinds.kind_of(m, t)] < rank[kinds.FIXTURES[f]]]
    assert low == [], 'give these tests the kind of their fixture in test/support/kinds.py'


def test_every_collected_test_has_exactly_one_kind_marker(request: pytest.FixtureRequest) -> None:
    wrong = [(item.nodeid, [k for k in kinds.KINDS if item.get_closest_marker(k)])
             for item in request.session.items]
    assert [w for w in wrong if len(w[1]) != 1] == []
    assert request.node.get_closest_marker('core') is not None


def test_the_xdist_schedule_names_only_modules_and_tests_that_exist() -> None:
    """support/schedule.py: its groups and its longest-first list name what exists."""
    tests = {f'{m}::{t}' for m, tree in _modules().items() for t in _tests(tree)}
    gone = [k for k in schedule.GROUPS if k not in tests and k not in _modules()]
    assert gone == [], 'support/schedule.py GROUPS names modules or tests that are gone'
    scopes = set(schedule.GROUPS.values()) | set(_modules())
    assert [s for s in schedule.LONGEST if s not in scopes] == []
    assert len(set(schedule.LONGEST)) == len(schedule.LONGEST)
    assert schedule.scope_of('test/test_campaign.py::test_cli_errors_are_one_line[a-b]') \
        == 'test_campaign.py'
    assert schedule.scope_of(
        'test/test_campaign.py::test_fixed_seed_campaign_succeeds_by_truth') == 'fixed_campaign'
    assert schedule.scope_of('test/test_figures.py::test_cli_error_paths') == 'run_bag'
    assert schedule.rank('test/test_wire.py::test_no_ros_imports') == len(schedule.LONGEST)
