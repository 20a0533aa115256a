"""`make run`, `make headless` and `make campaign` leave `git status` clean.

What they write under bags/ is ignored; the committed reference outputs live apart, in
bags/reference/, and stay tracked.
"""
from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent


def _git(*args: str) -> subprocess.CompletedProcess[str]:
    return subprocess.run(['git', *args], cwd=ROOT, capture_output=True, text=True, timeout=30)


pytestmark = pytest.mark.skipif(
    shutil.which('git') is None or _git('rev-parse', '--git-dir').returncode != 0,
    reason='not a git checkout')


def _make_outputs() -> list[str]:
    text = (ROOT / 'Makefile').read_text()
    paths = {p for p in re.findall(r'(bags/[\w./-]+)', text)
             if not p.startswith('bags/reference/')}  # `make reference` writes tracked files
    assert paths, 'the Makefile writes nothing under bags/?'
    return sorted(paths)


@pytest.mark.parametrize('path', _make_outputs())
def test_what_make_writes_is_ignored(path: str) -> None:
    for p in (path, f'{path}/x', f'{path}.summary.json', f'{path}_fig5_trajectory.png'):
        assert _git('check-ignore', '-q', '--no-index', p).returncode == 0, f'{p} not ignored'


def test_the_reference_outputs_are_tracked() -> None:
    tracked = _git('ls-files', 'bags/reference').stdout.split()
    assert 'bags/reference/paper_run.mcap' in tracked
    assert 'bags/reference/campaign/report.md' in tracked
    ref = 'bags/reference/paper_run.mcap'
    assert _git('check-ignore', '-q', '--no-index', ref).returncode == 1
