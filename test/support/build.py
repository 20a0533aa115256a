"""The colcon install under test, when ``make test`` builds it beside the tests.

``make test`` runs ``make build`` (colcon, about 20 s) in the background while the suite runs
and writes the build's exit code to ``$ROVER_BUILD_RC`` when it is done. A test that reads
``install/`` first calls :func:`wait_for_build`. Without that variable (a bare ``pytest``, or
``make test-ros``, which builds first) there is nothing to wait for.
"""
from __future__ import annotations

import os
from pathlib import Path

import pytest

from support.waits import wait_until

BUILD_WAIT_S = 600.0  # a hang guard on a loaded machine, not a timing claim


def wait_for_build(timeout_s: float = BUILD_WAIT_S) -> None:
    """Wait until the background build is done; fail the test if it failed or never ended."""
    rc_file = os.environ.get('ROVER_BUILD_RC')
    if not rc_file:
        return
    path = Path(rc_file)
    if not wait_until(path.is_file, timeout_s, poll_s=0.2):
        pytest.fail(f'the background build wrote no {path} within {timeout_s:.0f} s')
    rc = path.read_text().strip()
    if rc != '0':
        pytest.fail(f'make build failed (exit {rc}): see build.log')
