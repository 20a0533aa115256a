"""Test-run environment: an isolated ROS domain and localhost-only discovery, set at import.

Every DDS participant of this run (in-process contexts and the processes the tests start,
which inherit os.environ) shares one domain derived from the pid, in 100-200 so that it
differs from other runs on the machine and from the 40-60 that test_bag_* pick for
themselves (their ros_test_env sets and then restores these variables). Under pytest-xdist
each worker has a domain of its own (test/support/domains.py).
"""
from __future__ import annotations

import os
import sys
from pathlib import Path

from support.domains import session_domain

ROOT = Path(__file__).resolve().parent.parent

os.environ['ROS_DOMAIN_ID'] = str(session_domain(100, 101))
os.environ['ROS_AUTOMATIC_DISCOVERY_RANGE'] = 'LOCALHOST'
if not os.environ.get('AMENT_PREFIX_PATH'):
    os.environ['AMENT_PREFIX_PATH'] = f'{ROOT / "install"}:{ROOT / ".venv"}'

# The packages from src/ (as the Makefile's PYTHONPATH), for a bare `pytest` too; exported so
# that subprocesses (`python -m rover_...`) find them as well.
_src = [str(p) for p in sorted((ROOT / 'src').glob('rover_*')) if p.is_dir()]
_missing = [p for p in _src if p not in sys.path]
if _missing:
    sys.path[:0] = _missing
    os.environ['PYTHONPATH'] = os.pathsep.join(
        _missing + [p for p in os.environ.get('PYTHONPATH', '').split(os.pathsep) if p])


import pytest  # noqa: E402

# The launcher's DDS discovery profile, as its command line sets it (rover_bringup.dds):
# in-process graphs then discover as fast as launched ones.
from rover_bringup.dds import use_fast_discovery  # noqa: E402

use_fast_discovery()

from support import kinds, schedule  # noqa: E402
from support.kind_guard import KindGuard  # noqa: E402

_GUARD = KindGuard()


def pytest_configure(config: pytest.Config) -> None:
    """Hold every test to its kind from now on (support/kind_guard.py)."""
    _GUARD.install()


@pytest.hookimpl(tryfirst=True)  # before -m selects by these markers
def pytest_collection_modifyitems(items: list[pytest.Item]) -> None:
    """Mark each test with its kind (core, ros or process) and slow, from support/kinds.py.

    In a pytest-xdist worker, also put the longest scopes first (support/schedule.py); every
    worker sorts the same way, so they all collect the same list, as xdist requires.
    """
    if os.environ.get('PYTEST_XDIST_WORKER'):
        items.sort(key=lambda item: schedule.rank(item.nodeid))  # stable: file order within
    for item in items:
        module = item.path.name
        if module not in kinds.MODULES:
            continue  # test_kinds.py fails, naming the module
        function = getattr(item, 'originalname', item.name)
        kind = kinds.kind_of(module, function)
        if kind == 'core' and any(kinds.FIXTURES.get(f) not in (None, 'core')
                                  for f in item.fixturenames):
            kind = 'ros'  # test_kinds.py fails, naming the test and its fixture
        item.add_marker(getattr(pytest.mark, kind))
        if kinds.is_slow(module, function):
            item.add_marker(pytest.mark.slow)


@pytest.hookimpl(hookwrapper=True)
def pytest_runtest_protocol(item: pytest.Item, nextitem: pytest.Item | None) -> object:
    """Hold the test, its fixtures included, to its kind while it runs."""
    kind = next((k for k in kinds.KINDS if item.get_closest_marker(k)), None)
    _GUARD.enter(item.nodeid, kind)
    try:
        yield
    finally:
        _GUARD.leave()


@pytest.fixture(autouse=True)
def _held_to_its_kind(request: pytest.FixtureRequest) -> object:
    """Fail a test that did what its kind excludes, even if its code caught the KindError."""
    yield
    found = _GUARD.violations.pop(request.node.nodeid, [])
    if found:
        pytest.fail('\n'.join(found), pytrace=False)


@pytest.fixture(scope='session')
def run_bag(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """Record the short run (test/support/short_run.py) once per test session."""
    from support.short_run import record_short_run
    return record_short_run(tmp_path_factory.mktemp('shortrun'))


@pytest.hookimpl(optionalhook=True)  # a hook of pytest-xdist, if installed
def pytest_xdist_make_scheduler(config: pytest.Config, log: object) -> object:
    """With ``--dist loadscope``: whole scopes of support/schedule.py, the longest first."""
    if config.getvalue('dist') != 'loadscope':
        return None
    from xdist.scheduler import LoadScopeScheduling

    class ScopeScheduling(LoadScopeScheduling):  # type: ignore[misc]
        def _split_scope(self, nodeid: str) -> str:
            return schedule.scope_of(nodeid)

    config.option.loadscopereorder = False  # keep the collection's order (longest first)
    return ScopeScheduling(config, log)
