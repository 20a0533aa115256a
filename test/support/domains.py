"""The ROS domains of a test run: one per pytest process, distinct between pytest-xdist workers.

A plain ``pytest`` run is one process: its domains are derived from its pid, as before. Under
pytest-xdist (``make test`` runs ``pytest -n 3``) every worker is a process of its own that
imports test/conftest.py; the workers of one run share ``PYTEST_XDIST_TESTRUNUID`` and are
numbered by ``PYTEST_XDIST_WORKER`` (``gw0``, ``gw1``, ...), so that worker ``i`` takes the
``i``-th domain after the run's base and no two workers of a run share one.
"""
from __future__ import annotations

import os


def worker_index() -> int:
    """Return this pytest-xdist worker's number (``gw3`` -> 3); 0 without xdist."""
    name = os.environ.get('PYTEST_XDIST_WORKER', '')
    return int(name[2:]) if name.startswith('gw') and name[2:].isdigit() else 0


def worker_count() -> int:
    """Return the number of pytest-xdist workers of this run; 1 without xdist."""
    try:
        return max(1, int(os.environ.get('PYTEST_XDIST_WORKER_COUNT', '1')))
    except ValueError:
        return 1


def _run_base() -> int:
    """Return a number shared by the processes of this run and (likely) differing from others'."""
    uid = os.environ.get('PYTEST_XDIST_TESTRUNUID', '')
    try:
        return int(uid, 16) if os.environ.get('PYTEST_XDIST_WORKER') and uid else os.getpid()
    except ValueError:
        return os.getpid()


def session_domain(low: int, size: int, offset: int = 0) -> int:
    """Return this process's domain in ``[low, low + size)``; distinct per worker of a run.

    Without xdist: ``low + (pid + offset) % size`` (a separate run likely gets another one).
    """
    return low + (_run_base() + offset + worker_index()) % size


def worker_slice(low: int, high: int) -> range:
    """Return this worker's share of the domains ``[low, high]`` (all of them without xdist).

    The shares of the workers of a run do not overlap (each has at least one domain).
    """
    n = min(worker_count(), high - low + 1)
    size = (high - low + 1) // n
    start = low + (worker_index() % n) * size
    return range(start, start + size)
