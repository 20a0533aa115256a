"""Hiccups and limits: a paused node in real time, and the wall timeout in every mode.

Real time, one process per node: ekf_slam, or the simulator, is SIGSTOPped for a while mid-run
and SIGCONTed; the run goes on to its end (no stall), and the pause is reported (late
commands, simulator overruns). Two cases here (slow: real time); bench/faults.py runs 0.2,
0.5, 1 and 2 s for both nodes.

``--wall-timeout`` ends a run whatever the executor and mode, also one process with the
EventsExecutor kept busy by a lockstep graph (the supervision runs in a thread of its own).
"""
from __future__ import annotations

import sys
from pathlib import Path
from typing import Any

import pytest

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / 'bench'))
from faults import run_with_pause, scenario_file  # noqa: E402

from rover_bringup.config import default_config_path  # noqa: E402
from rover_bringup.launcher import EXIT_CODES, LaunchConfig, launch  # noqa: E402

DURATION_S = 9.0  # the pause starts at sim t = 2 s: 5 s of run after it, for a loaded machine
DT_S = 0.09


@pytest.mark.parametrize('node, pause_s', [('ekf_slam', 2.0), ('simulator', 2.0)])
def test_a_paused_node_in_real_time_does_not_end_the_run(tmp_path: Path, node: str,
                                                         pause_s: float) -> None:
    rc, out, summary = run_with_pause(tmp_path, node, pause_s, DURATION_S)
    assert summary is not None, out
    g = summary['graph']
    assert rc == EXIT_CODES['duration'] == g['exit_code'], (g['end_reason'], out[-3000:])
    assert g['end_kind'] == 'duration' and g['failure'] is None
    # every step accounted for: taken (a row) or given up (counted, listed)
    steps = int(DURATION_S / DT_S + 1e-9) + 1
    assert summary['steps'] + g['steps_lost_by_monitor'] == steps, g
    assert len(g['lost_step_times_s']) == g['steps_lost_by_monitor']
    sim = g['simulator']
    if node == 'simulator':  # its own tick came late: an overrun at least as long as the pause
        assert sim['overruns'] >= 1 and sim['longest_gap_s'] >= pause_s, sim
    else:  # the chain could not command the steps of the pause in time
        assert sim['late_commands'] >= 1, sim
        assert g['steps_lost_by_monitor'] == 0, g  # every late step got its own command
    assert 'hiccups:' in out


def _long_run(tmp_path: Path, **kw: Any) -> dict[str, Any]:
    summary, _rows = launch(LaunchConfig(params=str(default_config_path('params.yaml')),
                                         scenario=str(scenario_file(tmp_path / 's.yaml', 400.0)),
                                         quiet=True, wall_timeout_s=3.0, **kw))
    return summary


@pytest.mark.parametrize('kw', [
    {},  # one process, lockstep, EventsExecutor: the busy case
    {'executor': 'single'},
    {'clock': 'realtime'},
    {'processes': 'many'},
], ids=['one-events', 'one-single', 'one-realtime', 'many'])
def test_the_wall_timeout_ends_a_run_in_every_executor_and_mode(tmp_path: Path,
                                                                kw: dict[str, Any]) -> None:
    g = _long_run(tmp_path, **kw)['graph']
    assert g['end_kind'] == 'wall_timeout' and g['exit_code'] == EXIT_CODES['wall_timeout'], g
    assert g['end_reason'] == 'wall timeout' and g['failure'] is None
