"""The launcher CLI as a child process, and its node processes (tests and bench/faults.py).

:class:`LaunchProcess` runs ``python -m rover_bringup.launcher`` in its own session and collects
its output; :func:`node_pids` finds its node children by module (from the graph table);
:func:`scenario_file` writes the paper scenario with another duration, :func:`dense_scenario`
a short world with many landmarks in view.
"""
from __future__ import annotations

import json
import os
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from queue import Empty, Queue
from typing import Any, Callable, Mapping, Sequence

import yaml

from rover_common import graph

ROOT = Path(__file__).resolve().parents[2]
CONFIG = ROOT / 'src' / 'rover_bringup' / 'config'
MODULE_OF = {name: entry.module for name, entry in graph.NODES.items()}  # the graph table's


def children_of(pid: int) -> list[int]:
    """Return the pids of a process's children (none when it is gone)."""
    try:
        return [int(p) for p in Path(f'/proc/{pid}/task/{pid}/children').read_text().split()]
    except OSError:
        return []


def alive(pid: int) -> bool:
    """Return whether the process runs (not gone, not a zombie)."""
    try:
        stat = Path(f'/proc/{pid}/stat').read_text()
    except OSError:
        return False
    return stat.rsplit(')', 1)[1].split()[0] != 'Z'


def node_pids(launcher_pid: int) -> dict[str, int]:
    """Return the launcher's children by node name."""
    out = {}
    for pid in children_of(launcher_pid):
        try:
            cmd = Path(f'/proc/{pid}/cmdline').read_bytes().split(b'\0')
        except OSError:
            continue
        for name, mod in MODULE_OF.items():
            if mod.encode() in cmd:
                out[name] = pid
    return out


def scenario_file(path: Path, duration_s: float, **extra: Any) -> Path:
    """Write the paper scenario, its duration (and ``extra`` keys) changed, to ``path``."""
    doc = yaml.safe_load((CONFIG / 'scenario_paper.yaml').read_text())
    doc['scenario']['duration_s'] = duration_s
    doc['scenario'].update(extra)
    path.write_text(yaml.safe_dump(doc))
    return path


def dense_scenario(path: Path, n_landmarks: int, duration_s: float, seed: int = 7) -> Path:
    """Write a short scenario with ``n_landmarks`` all within 2.5 m of the start (in view)."""
    import math

    import numpy as np
    rng = np.random.default_rng(seed)
    r = 2.5 * np.sqrt(rng.uniform(0.05, 1.0, n_landmarks))  # all within the 3 m range
    a = rng.uniform(-math.pi, math.pi, n_landmarks)
    pts = ', '.join(f'[{1.0 + x:.4f}, {3.0 + y:.4f}]' for x, y in zip(r * np.cos(a),
                                                                      r * np.sin(a)))
    path.write_text(f'scenario:\n  name: dense\n  seed: 2\n  duration_s: {duration_s}\n'
                    '  start: [1.0, 3.0, 0.0]\n  goal: [9.0, 1.0]\n  rough_regions: []\n'
                    f'  landmarks: [{pts}]\n')
    return path


class LaunchProcess:
    """The launcher CLI in its own session, its output collected line by line."""

    def __init__(self, args: Sequence[str], workdir: Path,
                 env: Mapping[str, str] | None = None) -> None:
        self.json = workdir / 'summary.json'
        self.cmd = [sys.executable, '-m', 'rover_bringup.launcher', '--json', str(self.json),
                    *args]
        self.t0 = time.monotonic()
        self.proc = subprocess.Popen(self.cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                                     text=True, start_new_session=True, cwd=str(ROOT),
                                     env=None if env is None else dict(env))
        self.lines: list[str] = []
        self._queue: Queue[str] = Queue()
        out = self.proc.stdout
        assert out is not None
        self._reader = threading.Thread(
            target=lambda: [self._queue.put(x) for x in iter(out.readline, '')], daemon=True)
        self._reader.start()

    def _pump(self, timeout: float) -> bool:
        try:
            self.lines.append(self._queue.get(timeout=timeout))
            return True
        except Empty:
            return False

    def wait_for(self, pred: Callable[[str], bool], timeout_s: float) -> bool:
        """Collect output until a line satisfies ``pred``; False on exit or timeout."""
        deadline = time.monotonic() + timeout_s
        while not any(pred(x) for x in self.lines):
            if self.proc.poll() is not None and self._queue.empty():
                return False
            if time.monotonic() > deadline:
                return False
            self._pump(0.05)
        return True

    def wait_progress(self, timeout_s: float = 90.0) -> bool:
        """Until the first '[launch] sim t=' progress line (step 0 done)."""
        return self.wait_for(lambda x: x.startswith('[launch] sim t='), timeout_s)

    def finish(self, timeout_s: float = 60.0) -> tuple[int | None, str, dict[str, Any] | None]:
        """Wait for the launcher's exit; (exit code or None, output, JSON summary or None)."""
        try:
            rc: int | None = self.proc.wait(timeout=timeout_s)
        except subprocess.TimeoutExpired:
            rc = None
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(timeout=10)
        self._reader.join(timeout=5.0)
        while self._pump(0.0):
            pass
        summary = json.loads(self.json.read_text()) if self.json.exists() else None
        return rc, ''.join(self.lines), summary

    def kill(self) -> None:
        """SIGKILL the launcher's session if it is still up; remove its temporary directory."""
        if self.proc.poll() is None:
            os.killpg(self.proc.pid, signal.SIGKILL)
            self.proc.wait(timeout=10)
        self.remove_tmp()

    def remove_tmp(self) -> None:
        """Remove the temporary directory a SIGKILLed launcher leaves (named by its pid)."""
        import glob
        import shutil
        for d in glob.glob(os.path.join(tempfile.gettempdir(), f'rover_launch_{self.proc.pid}_*')):
            shutil.rmtree(d, ignore_errors=True)
