"""Issue 9: the launcher supervises its nodes.

Issue 9, supervision: a dead or stalled node ends the run with a named reason and a finalised
bag; children never outlive the launcher, even when it is SIGKILLed.
"""
from __future__ import annotations

import os
import signal
from pathlib import Path

import pytest

from rover_bag import BagError, open_bag
from rover_bringup.launcher import EXIT_CODES
from rover_bringup.recording import GRAPH_TOPICS
from rover_common import graph
from support.processes import LaunchProcess, alive, node_pids, scenario_file
from support.waits import wait_until

CLOCK = graph.default_name('clock')


def _start(tmp_path: Path, *extra: str) -> LaunchProcess:
    scenario = scenario_file(tmp_path / 's.yaml', 400.0)
    lp = LaunchProcess(['--processes', 'many', '--record', str(tmp_path / 'run.mcap'),
                        '--scenario', str(scenario), '--wall-timeout', '200', *extra], tmp_path)
    if not lp.wait_progress(120.0):
        lp.kill()
        pytest.fail('launcher made no progress:\n' + ''.join(lp.lines))
    return lp


def _flushed_steps(bag: Path) -> int:
    """Count the steps (clock messages) the running recorder has flushed to ``bag`` so far."""
    try:
        with open_bag(bag, recover=True) as b:
            return sum(t.message_count for t in b.info.topics if t.name == CLOCK)
    except (BagError, OSError):  # not created yet, or no complete record yet
        return 0


def test_a_killed_node_ends_the_run_named_and_the_bag_keeps_every_topic(tmp_path: Path) -> None:
    lp = _start(tmp_path)
    path = tmp_path / 'run.mcap'
    try:
        # mid-run: some steps flushed to the bag (the recorder flushes a chunk every 1 s)
        assert wait_until(lambda: _flushed_steps(path) >= 3, 60.0, poll_s=0.2), lp.lines
        os.kill(node_pids(lp.proc.pid)['ekf_slam'], signal.SIGKILL)
        rc, out, summary = lp.finish(60.0)
    finally:
        lp.kill()
    assert rc == EXIT_CODES['node_died'] == 3, out
    assert summary is not None
    g = summary['graph']
    assert g['failure']['node'] == 'ekf_slam' and g['failure']['signal'] == 'SIGKILL', g
    assert 'node ekf_slam died (killed by SIGKILL)' in out
    with open_bag(tmp_path / 'run.mcap') as bag:  # finalised: opens without recovery
        assert not bag.info.recovered
        counts = {t.name: t.message_count for t in bag.info.topics}
    # every graph topic is in the bag (the live view's /viz/* marker scenes are recorded too)
    assert set(GRAPH_TOPICS) <= set(counts), counts
    assert all(t in GRAPH_TOPICS or t.startswith('/viz/') for t in counts), counts
    # everything up to the death: every topic, at most its last step missing. The simulator
    # runs one step ahead of the chain; the killed node's own last message can also be lost in
    # flight (a SIGKILLed writer may deliver it to the next node and not to the recorder).
    steps = summary['graph']['simulator']['published_steps']
    killed = ('/slam/pose', '/slam/landmarks')
    assert min(counts[t] for t in GRAPH_TOPICS if t not in killed) >= steps - 1 > 0, (
        steps,
        counts,
    )
    assert min(counts[t] for t in killed) >= steps - 2, (steps, counts)
    # nothing of the running nodes is lost; of the killed node, at most its last message per
    # topic (delivered to some readers, not to the recorder), counted apart
    rec = summary['recording']
    assert rec['lost'] == 0, rec
    assert rec['lost_from_failed_node'] <= len(killed), rec
    assert {t for t, v in rec['topics'].items() if v.get('from_failed_node')} == set(killed), rec


def test_a_stalled_node_ends_the_run_within_the_stall_timeout(tmp_path: Path) -> None:
    lp = _start(tmp_path, '--stall-timeout', '5')
    try:
        pid = node_pids(lp.proc.pid)['di_controller']
        os.kill(pid, signal.SIGSTOP)
        rc, out, summary = lp.finish(60.0)
    finally:
        lp.kill()
    assert rc == EXIT_CODES['stalled'] == 4, out
    assert summary is not None and summary['graph']['end_kind'] == 'stalled'
    # the stopped controller's thrust is missing; on a loaded machine a step's guidance outputs
    # can be late too (seen once at load 10 with a 2 s stall timeout), never a later node's
    missing = summary['graph']['failure']['missing_topics']
    assert missing[-1] == '/control/thrust', summary['graph']
    assert set(missing) <= {'/guidance/setpoint', '/guidance/velocity', '/control/thrust'}, missing
    assert 'stalled: step t=' in out and '/control/thrust)' in out
    assert not alive(pid)


def test_children_die_with_a_sigkilled_launcher(tmp_path: Path) -> None:
    lp = _start(tmp_path)
    pids = list(node_pids(lp.proc.pid).values())
    try:
        assert len(pids) == 6, pids
        # the recorder has flushed a chunk (every 1 s), which must survive the SIGKILL
        path = tmp_path / 'run.mcap'
        assert wait_until(lambda: _flushed_steps(path) > 0, 60.0, poll_s=0.2), lp.lines
        os.kill(lp.proc.pid, signal.SIGKILL)
        lp.proc.wait(timeout=10)
        # they notice the death (how soon: bench/faults.py --only 'SIGKILL launcher')
        wait_until(lambda: not any(alive(p) for p in pids), 30.0)
        survivors = [p for p in pids if alive(p)]
        assert survivors == [], survivors
        with open_bag(tmp_path / 'run.mcap', recover=True) as bag:  # what the recorder flushed
            assert bag.info.message_count > 0
    finally:
        for p in pids:
            if alive(p):
                os.kill(p, signal.SIGKILL)
        lp.kill()


def test_a_crashing_callback_in_one_process_ends_the_run_as_a_dead_node(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    from rover_bringup.config import default_config_path
    from rover_bringup.launcher import LaunchConfig, launch
    import rover_guidance.guidance_node as guidance
    original = guidance.GuidanceNode.offer

    def offer(self: object, topic: str, t_ns: int, value: object) -> None:
        if t_ns >= 20 * 90_000_000:
            raise RuntimeError('injected crash')
        original(self, topic, t_ns, value)  # type: ignore[arg-type]
    monkeypatch.setattr(guidance.GuidanceNode, 'offer', offer)
    summary, rows = launch(LaunchConfig(params=str(default_config_path('params.yaml')),
                                        scenario=str(scenario_file(tmp_path / 's.yaml', 9.0)),
                                        quiet=True,
                                        stall_timeout_s=2.0, wall_timeout_s=60.0))
    g = summary['graph']
    assert g['exit_code'] == EXIT_CODES['node_died'], g
    assert 'injected crash' in g['failure']['error'], g
    assert len(rows) == 20
