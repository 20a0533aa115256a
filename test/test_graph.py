"""The whole graph on a short scenario.

One process, one process per node, and the headless
runner give the same trajectory for the same seed (item 6); no child process outlives a run;
the launcher CLI stops cleanly on Ctrl-C (SIGINT).
"""
from __future__ import annotations

import math
import os
import signal
import subprocess
import sys
import threading
import time
from pathlib import Path
from queue import Empty, Queue
from typing import Any, Iterator

import pytest

from support.graph_helpers import PARAMS, write_scenario
from rover_bringup.runner import RunResult, run
from rover_bringup.config import resolve_all
from rover_bringup.launcher import LaunchConfig, launch
from rover_common import codec

DT_S = 0.09
TOLERANCE_M = 1e-9
DURATION_S = 27.0


def _scenario(path: Path, duration_s: float) -> Path:
    return write_scenario(path, duration_s=duration_s)


@pytest.fixture(scope='module')
def scenario(tmp_path_factory: pytest.TempPathFactory) -> Path:
    return _scenario(tmp_path_factory.mktemp('graph') / 'short.yaml', DURATION_S)


@pytest.fixture(scope='module')
def headless(scenario: Path) -> RunResult:
    return run(resolve_all(PARAMS, scenario))


def _launch(scenario: Path, processes: str,
            wall_timeout_s: float) -> tuple[dict[str, Any], list[dict[str, float]]]:
    return launch(LaunchConfig(params=str(PARAMS), scenario=str(scenario), processes=processes,
                               quiet=True, wall_timeout_s=wall_timeout_s))


@pytest.fixture(scope='module')
def one_process(scenario: Path) -> tuple[dict[str, Any], list[dict[str, float]]]:
    return _launch(scenario, 'one', 120.0)


class _RecordingPopen(subprocess.Popen):  # type: ignore[type-arg]
    started: list[subprocess.Popen[bytes]] = []

    def __init__(self, *args: Any, **kwargs: Any) -> None:
        super().__init__(*args, **kwargs)
        _RecordingPopen.started.append(self)


@pytest.fixture(scope='module')
def many_processes(
    scenario: Path,
) -> Iterator[tuple[dict[str, Any], list[dict[str, float]], list[Any]]]:
    original = subprocess.Popen
    _RecordingPopen.started = []
    subprocess.Popen = _RecordingPopen  # type: ignore[misc]  # the launcher's children, to check them
    try:
        summary, rows = _launch(scenario, 'many', 150.0)
    finally:
        subprocess.Popen = original  # type: ignore[misc]
    children = list(_RecordingPopen.started)
    try:
        yield summary, rows, children
    finally:
        for c in children:  # only if the launcher failed to stop them
            if c.poll() is None:
                c.kill()
                c.wait(timeout=10)


def _check_rows(rows: list[dict[str, float]], summary: dict[str, Any]) -> None:
    n = int(math.floor(DURATION_S / DT_S + 1e-9)) + 1
    assert len(rows) == n == summary['steps']
    assert [r['t_s'] for r in rows] == [codec.step_time_ns(k, DT_S) * 1e-9 for k in range(n)]
    assert summary['detections'] >= 1 and summary['first_detection_time_s'] is not None
    assert summary['false_detections_on_normal_ground'] == 0
    assert all(math.isfinite(v) for r in rows for v in r.values())


def test_headless_detects(headless: RunResult) -> None:
    _check_rows(headless.rows, headless.summary)
    assert headless.summary['first_detection_time_s'] < 20.0


def test_one_process_graph_detects_with_consecutive_stamps(one_process: Any) -> None:
    summary, rows = one_process
    assert summary['graph']['end_reason'] == 'duration'
    assert summary['graph']['steps_lost_by_monitor'] == 0
    _check_rows(rows, summary)


def test_many_process_graph_detects_with_consecutive_stamps(many_processes: Any) -> None:
    summary, rows, _ = many_processes
    assert summary['graph']['end_reason'] == 'duration'
    assert summary['graph']['steps_lost_by_monitor'] == 0
    _check_rows(rows, summary)


def _max_difference(
    a: list[dict[str, float]], b: list[dict[str, float]]
) -> tuple[float, int, str]:
    worst = (0.0, -1, '')
    for k, (ra, rb) in enumerate(zip(a, b)):
        for key in ('x_m', 'y_m', 'x_est_m', 'y_est_m'):
            d = abs(ra[key] - rb[key])
            if not d <= worst[0]:
                worst = (d, k, key)
    return worst


def test_same_trajectory_one_process_many_processes_headless(headless: RunResult, one_process: Any,
                                                             many_processes: Any) -> None:
    """Item 6: the three ways of running give the same trajectory to 1e-9 m at every step."""
    ref = headless.rows
    for label, rows in (('one process', one_process[1]), ('many processes', many_processes[1])):
        assert len(rows) == len(ref), f'{label}: {len(rows)} steps, headless {len(ref)}'
        d, k, key = _max_difference(rows, ref)
        assert d <= TOLERANCE_M, f'{label} differs from headless by {d:g} m in {key} at step {k}'
    assert (
        one_process[0]['first_detection_time_s']
        == many_processes[0]['first_detection_time_s']
        == headless.summary['first_detection_time_s']
    )


def _gone(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return True
    try:  # still there: a zombie that nobody reaped counts as left behind too
        return Path(f'/proc/{pid}/stat').read_text().split(') ')[1].startswith('X')
    except OSError:
        return True


def _group_gone(pgid: int) -> bool:
    try:
        os.killpg(pgid, 0)
    except ProcessLookupError:
        return True
    return False


def _children_of(pid: int) -> list[int]:
    try:
        return [int(p) for p in Path(f'/proc/{pid}/task/{pid}/children').read_text().split()]
    except OSError:
        return []


def test_many_process_run_leaves_no_child(many_processes: Any) -> None:
    _, _, children = many_processes
    assert len(children) == 6
    assert all(c.returncode is not None for c in children), [
        c.args for c in children if c.returncode is None
    ]
    assert all(_gone(c.pid) and _group_gone(c.pid) for c in children)  # own sessions: pgid == pid
    assert not [p for p in _children_of(os.getpid()) if Path(f'/proc/{p}/cmdline').exists()
                and b'rover_' in Path(f'/proc/{p}/cmdline').read_bytes()]


def test_launcher_cli_stops_on_sigint(tmp_path: Path) -> None:
    scenario = _scenario(tmp_path / 'long.yaml', 300.0)
    proc = subprocess.Popen(
        [
            sys.executable,
            '-m',
            'rover_bringup.launcher',
            '--processes',
            'many',
            '--scenario',
            str(scenario),
            '--wall-timeout',
            '120',
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
        start_new_session=True,
    )
    lines: list[str] = []
    queue: Queue[str] = Queue()
    reader = threading.Thread(
        target=lambda: [queue.put(x) for x in iter(proc.stdout.readline, '')],  # type: ignore[union-attr]
        daemon=True,
    )
    reader.start()
    children: list[int] = []
    try:
        deadline = time.monotonic() + 90.0
        while not any(line.startswith('[launch] sim t=') for line in lines):
            try:
                lines.append(queue.get(timeout=max(0.01, deadline - time.monotonic())))
            except Empty:
                pytest.fail('no progress line within 90 s:\n' + ''.join(lines))
            assert proc.poll() is None, (
                f'launcher exited early ({proc.returncode}):\n{"".join(lines)}'
            )
        children = _children_of(proc.pid)
        assert len(children) == 6, children
        os.killpg(proc.pid, signal.SIGINT)  # what a terminal's Ctrl-C does to the foreground group
        rc = proc.wait(timeout=60.0)  # a hang guard (timed by bench/faults.py --only SIGINT)
        reader.join(timeout=5.0)
        while not queue.empty():
            lines.append(queue.get())
        out = ''.join(lines)
        assert rc == 130, f'exit code {rc}:\n{out}'
        assert 'ended by: interrupted' in out, out
        assert 'Traceback' not in out, out
        assert all(_gone(p) for p in children), [p for p in children if not _gone(p)]
        assert _group_gone(proc.pid) and all(_group_gone(p) for p in children)
    finally:
        for pid in children:
            if not _gone(pid):
                os.kill(pid, signal.SIGKILL)
        if proc.poll() is None:
            os.killpg(proc.pid, signal.SIGKILL)
            proc.wait(timeout=10)
