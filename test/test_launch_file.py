"""The launch file ``rover_bringup/launch/rover.launch.py`` and the plan it lays out.

The plan (``rover_bringup.launch_plan``) is plain data and is tested everywhere. The launch
file itself needs launch and launch_ros, which are not on PyPI: its run test is skipped, with
that reason, where they do not import, and runs the paper scenario where they do.
"""
from __future__ import annotations

import importlib.util
import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from support.build import wait_for_build

from rover_bringup.launch_plan import (RECORDER_NODE, REALTIME_WATCHDOG_PERIODS, PlanError,
                                       plan)
from rover_common import graph

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / 'src' / 'rover_bringup' / 'config'
PARAMS = str(CONFIG / 'params.yaml')
SCENARIO = str(CONFIG / 'scenario_paper.yaml')
LAUNCH_FILE = ROOT / 'src' / 'rover_bringup' / 'launch' / 'rover.launch.py'


def test_plan_is_the_graph_table_with_the_params_file_sections() -> None:
    nodes = plan(params=PARAMS, scenario=SCENARIO)
    assert [n.name for n in nodes] == list(graph.NODES)
    for n in nodes:
        entry = graph.NODES[n.name]
        assert (n.package, n.executable, n.namespace, n.remappings) == (
            entry.package, n.name, '/', ())
        assert n.parameters['scenario_file'] == str(Path(SCENARIO).resolve())
        assert n.parameters['dt_s'] == 0.09 and n.parameters['use_sim_time'] is True
    sim = nodes[0].parameters
    assert (sim['clock_mode'], sim['end_run']) == ('lockstep', True)
    assert sim['start_barrier_nodes'].split(',') == [n for n in graph.NODES if n != 'simulator']


def test_plan_record_realtime_namespace() -> None:
    nodes = plan(params=PARAMS, namespace='rover1', clock='realtime', record='bags/x.mcap')
    by_name = {n.name: n for n in nodes}
    rec = by_name[RECORDER_NODE]
    assert rec.package == 'rover_bringup' and rec.executable == 'record'
    assert rec.arguments[:2] == ('--output', str(Path('bags/x.mcap').resolve()))
    topics = rec.arguments[3:]
    assert '/rover1/clock' in topics and '/rover1/control/thrust' in topics
    assert not any('/viz/' in t for t in topics)  # nobody publishes them in this graph
    assert by_name['simulator'].parameters['start_barrier_nodes'].endswith(',' + RECORDER_NODE)
    assert by_name['simulator'].parameters['clock_mode'] == 'realtime'
    assert by_name['di_controller'].parameters['watchdog_periods'] == REALTIME_WATCHDOG_PERIODS
    assert all(n.namespace == '/rover1' and n.remappings == (('/clock', 'clock'),)
               for n in nodes)


@pytest.mark.parametrize('kwargs, message', [
    ({'clock': 'fast'}, "clock: 'fast' is not one of lockstep, realtime"),
    ({'namespace': '/bad ns'}, 'namespace:'),
    ({'params': '/nonexistent/params.yaml'}, 'params: no such file: /nonexistent/params.yaml'),
    ({'scenario': '/nonexistent/s.yaml'}, 'scenario: no such file: /nonexistent/s.yaml'),
])
def test_plan_refuses_a_bad_argument_in_one_line(kwargs: dict[str, str], message: str) -> None:
    args = {'params': PARAMS, **kwargs}
    with pytest.raises(PlanError) as err:
        plan(**args)
    assert message in str(err.value) and '\n' not in str(err.value)


def test_plan_refuses_an_unknown_parameter(tmp_path: Path) -> None:
    bad = tmp_path / 'params.yaml'
    bad.write_text('ekf_slam:\n  ros__parameters:\n    no_such_thing: 1\n')
    with pytest.raises(PlanError, match="params: ekf_slam: unknown parameter 'no_such_thing'"):
        plan(params=str(bad))


def test_launch_file_is_installed_by_setup_py() -> None:
    text = (ROOT / 'src' / 'rover_bringup' / 'setup.py').read_text()
    assert "'/launch', glob('launch/*.launch.py')" in text and LAUNCH_FILE.is_file()


_LAUNCH_MISSING = [m for m in ('launch', 'launch_ros') if importlib.util.find_spec(m) is None]


@pytest.mark.skipif(bool(_LAUNCH_MISSING), reason=(
    f'{" and ".join(_LAUNCH_MISSING)} not importable: launch and launch_ros are not on PyPI, '
    'so only a full ROS 2 install can run the launch file'))
def test_launch_file_runs_the_paper_scenario_to_the_goal(tmp_path: Path) -> None:
    """LaunchService on the installed launch file: the run ends at the goal, status 0."""
    wait_for_build()  # make test builds install/ beside the tests
    install = ROOT / 'install'
    code = ('import sys\n'
            'from launch import LaunchService\n'
            'from launch.actions import IncludeLaunchDescription\n'
            'from launch.launch_description_sources import PythonLaunchDescriptionSource\n'
            'ls = LaunchService()\n'
            'ls.include_launch_description(IncludeLaunchDescription(\n'
            '    PythonLaunchDescriptionSource(sys.argv[1]),\n'
            '    launch_arguments=[("record", sys.argv[2])]))\n'
            'sys.exit(ls.run())\n')
    bag = tmp_path / 'run'
    # the installed executables need the install's site-packages (their entry-point
    # metadata), not src/ as conftest puts it; where launch itself lives is kept
    site = sorted(install.glob('lib/python3*/site-packages'))
    keep = [p for p in os.environ.get('PYTHONPATH', '').split(os.pathsep)
            if p and not p.startswith(str(ROOT / 'src'))]
    env = {**os.environ, 'AMENT_PREFIX_PATH': f'{install}:{ROOT / ".venv"}',
           'PYTHONPATH': os.pathsep.join([*map(str, site), *keep])}
    proc = subprocess.run(
        [sys.executable, '-c', code, str(install / 'share/rover_bringup/launch/rover.launch.py'),
         str(bag)], env=env, capture_output=True, text=True, timeout=600)
    out = proc.stdout + proc.stderr
    assert proc.returncode == 0, out
    # the committed reference run of the paper scenario (make reference), not literals
    ref = json.loads((ROOT / 'bags' / 'reference' / 'paper_run.summary.json').read_text())
    assert f"goal: goal reached at t={ref['goal_reached_time_s']:.2f} s" in out, out
    from rover_bag import BagReader
    info = BagReader(bag).info
    assert len(info.topics) == 13 and all(t.message_count == ref['steps'] for t in info.topics)
