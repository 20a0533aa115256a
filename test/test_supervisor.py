"""The launcher's parts without a graph: spawn environment, commands, live view, Outcome.

The supervisor (rover_bringup.run.supervisor) starts every child the same way, with the DDS
discovery profile; the live view attaches through the run's public interface and spawns its
marker node through it; a run's one Outcome is set once, by whoever ends it first.
"""
from __future__ import annotations

import os
import signal
from pathlib import Path
from typing import Any

import pytest
import yaml

from rover_bringup import dds
from rover_bringup.config import default_config_path
from rover_bringup.run.graph_run import EXIT_CODES, GraphRun, Outcome
from rover_bringup.run.plan import LaunchConfig, plan_run
from rover_bringup.run.supervisor import ChildExit, Supervisor, spawn_env
from rover_common.ros import PARENT_PID_ENV

PARAMS = str(default_config_path('params.yaml'))


def test_a_child_gets_the_discovery_profile_and_the_parent_pid(
        monkeypatch: pytest.MonkeyPatch) -> None:
    for name in (*dds.PROFILE_ENVS, 'RMW_IMPLEMENTATION'):
        monkeypatch.delenv(name, raising=False)
    env = spawn_env()
    assert env[dds.PROFILE_ENV] == str(dds.profile_path())
    assert env[PARENT_PID_ENV] == str(os.getpid())
    assert dds.PROFILE_ENV not in os.environ  # the launcher's own environment is left alone


def test_child_commands_in_the_default_namespace_and_in_one_of_their_own() -> None:
    sup = Supervisor(params=PARAMS)
    try:
        cmd = sup.command('rover_sim.simulator_node', 'simulator',
                          {'clock_mode': 'realtime', 'seed': 3, 'start': (1.0, 2.0)})
        assert cmd[1:4] == ['-m', 'rover_sim.simulator_node', '--ros-args']
        assert cmd[4:6] == ['--params-file', PARAMS]
        assert cmd[6:] == ['-p', 'simulator:clock_mode:=realtime', '-p', 'simulator:seed:=3',
                           '-p', 'simulator:start:=[1.0, 2.0]']
        assert sup.context_args() == ['--ros-args', '--params-file', PARAMS]
    finally:
        sup.close()
    assert not Path(sup.tmpdir).exists()
    sup = Supervisor(params=PARAMS, namespace='/rover2')
    try:
        cmd = sup.command('rover_sim.simulator_node', 'simulator', {'seed': 3})
        params_file = cmd[cmd.index('--params-file') + 1]
        assert Path(params_file).parent == Path(sup.tmpdir)
        doc = yaml.safe_load(Path(params_file).read_text())
        assert doc['/rover2/simulator']['ros__parameters']['seed'] == 3
        assert cmd[-4:] == ['-r', '__ns:=/rover2', '-r', '/clock:=clock']
    finally:
        sup.close()


def test_an_exit_is_described_by_code_or_signal() -> None:
    assert ChildExit('ekf_slam', 1).description == 'exit code 1'
    assert ChildExit('ekf_slam', 1).signal is None
    killed = ChildExit('ekf_slam', -signal.SIGKILL)
    assert killed.description == 'killed by SIGKILL' and killed.signal == 'SIGKILL'


class Host:
    """A run's public interface, as the live view sees it, recording what it is asked."""

    def __init__(self, cfg: LaunchConfig) -> None:
        self.plan = plan_run(cfg)
        self.context: Any = None
        self.nodes: list[Any] = []
        self.spawned: list[tuple[str, str, dict[str, Any]]] = []

    def add_node(self, node: Any) -> None:
        self.nodes.append(node)

    def spawn(self, name: str, module: str, values: dict[str, Any]) -> Any:
        self.spawned.append((name, module, values))
        return None


def test_the_live_view_spawns_its_marker_node_through_the_run(tmp_path: Path) -> None:
    from rover_bringup.live_view import attach_live_view
    host = Host(LaunchConfig(params=PARAMS, scenario=str(default_config_path(
        'scenario_paper.yaml')), processes='many', record=str(tmp_path / 'run.mcap')))
    view = attach_live_view(host)
    try:
        (name, module, values), = host.spawned
        assert (name, module) == ('rover_markers', 'rover_bringup.markers_node')
        assert values['slam.max_detections_per_scan'] == \
            host.plan.values['ekf_slam']['max_detections_per_scan']
        assert host.nodes == []  # no bridge without --foxglove
    finally:
        view.close()


def test_an_outcome_carries_its_exit_code_and_the_first_end_wins() -> None:
    assert Outcome.ended('goal').exit_code == 0 and Outcome.ended('duration').exit_code == 1
    # the monitor's RunEnd kinds (rover_common.run_end): their own codes, the reason kept
    stuck = Outcome.ended('no progress for 120 s', 'no_progress')
    assert stuck.exit_code == 8 and stuck.reason == 'no progress for 120 s'
    assert Outcome.ended('goal reached, uncertain (95 % radius 0.43 m)',
                         'goal_uncertain').exit_code == 9
    assert Outcome.interrupted(signal.SIGTERM).exit_code == EXIT_CODES['interrupted_sigterm']
    died = Outcome.node_died(ChildExit('di_controller', -signal.SIGKILL), 3.5)
    assert died.failure == {'node': 'di_controller', 'returncode': -signal.SIGKILL,
                            'signal': 'SIGKILL', 'sim_time_s': 3.5}
    assert died.reason == 'node di_controller died (killed by SIGKILL) at sim t=3.50 s'
    stalled = Outcome.stalled(1.8, ['/control/thrust'], 5.31)
    assert stalled.exit_code == 4 and stalled.reason == (
        'stalled: step t=1.80 s incomplete after 5.3 s (missing /control/thrust)')
    run = GraphRun(LaunchConfig(params=PARAMS, scenario=None))  # configured, not started
    assert run.end(Outcome.wall_timeout()) is True
    assert run.end(Outcome.ended('goal')) is False  # too late: one outcome per run
    assert run.outcome == Outcome.wall_timeout() and run.outcome.exit_code == 5
