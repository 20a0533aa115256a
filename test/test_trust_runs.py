"""Whole launcher runs that must not look right when they are not (issue: trust).

* a real-time run with an intruder on /control/thrust goes on and reports it; with
  ``foreign_publishers: refuse`` the steps that need the refused topic cannot complete, and
  the run ends as foreign (exit 6) naming the topic and the intruder, not as stalled;
* a recording that hits a full disk (RLIMIT_FSIZE here) ends the run with exit 7, one line
  naming the path and the error, and the bag holds what the summary says it holds.
"""
from __future__ import annotations

import json
import os
import resource
import signal
import subprocess
import sys
import threading
from pathlib import Path

import rclpy
import yaml
from geometry_msgs.msg import WrenchStamped
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rosgraph_msgs.msg import Clock

from rover_bringup.config import default_config_path
from rover_bringup.launcher import LaunchConfig, launch
from rover_bringup.run.cli import foreign_line
from rover_common import graph
from rover_common.ros import CLOCK_SUB_QOS, CLOCK_TOPIC

RUN_TIMEOUT_S = 600  # a hang detector on a loaded machine, not a timing claim


def _short(tmp_path: Path, duration_s: float) -> Path:
    doc = yaml.safe_load(default_config_path('scenario_paper.yaml').read_text())
    doc['scenario']['duration_s'] = duration_s
    p = tmp_path / 'short.yaml'
    p.write_text(yaml.safe_dump(doc))
    return p


def test_a_realtime_run_reports_an_intruder_and_goes_on(tmp_path: Path) -> None:
    ctx = Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node('intruder', context=ctx)
    node.create_publisher(WrenchStamped, '/control/thrust', 10)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    stop = threading.Event()
    spinner = threading.Thread(target=lambda: [ex.spin_once(timeout_sec=0.05)
                                               for _ in iter(stop.is_set, True)], daemon=True)
    spinner.start()
    try:
        summary, _rows = launch(LaunchConfig(
            params=str(default_config_path('params.yaml')), scenario=str(_short(tmp_path, 3.6)),
            clock='realtime', quiet=True, wall_timeout_s=RUN_TIMEOUT_S))
    finally:
        stop.set()
        spinner.join(timeout=5)
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
    g = summary['graph']
    assert g['end_kind'] == 'duration', g['end_reason']  # real time goes on
    assert g['foreign_publishers'] == {'/control/thrust': ['/intruder']}
    # the simulator's own view, and the commands it took while the intruder was there (the
    # controller's: a message has no publisher identity in rclpy, so they are all suspect)
    sim = g['simulator']
    assert sim['foreign_publishers'] == {'/control/thrust': ['/intruder']}
    taken = sim['foreign_messages']['/control/thrust']
    assert taken >= 1
    assert foreign_line(g) == (f'  foreign publishers: /control/thrust: /intruder ({taken} '
                               f'messages taken by the simulator while it was there)')


def test_a_realtime_run_refusing_an_intruder_ends_as_foreign(tmp_path: Path) -> None:
    params = tmp_path / 'params.yaml'
    params.write_text(default_config_path('params.yaml').read_text().replace(
        'foreign_publishers: report', 'foreign_publishers: refuse'))
    thrust = graph.default_name('thrust')
    ctx = Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node('intruder', context=ctx)
    pubs: list[object] = []

    def on_clock(msg: Clock) -> None:  # joins once the run is under way (sim t >= 1 s)
        if msg.clock.sec >= 1 and not pubs:
            pubs.append(node.create_publisher(WrenchStamped, thrust, 10))
    node.create_subscription(Clock, CLOCK_TOPIC, on_clock, CLOCK_SUB_QOS)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    stop = threading.Event()
    spinner = threading.Thread(target=lambda: [ex.spin_once(timeout_sec=0.05)
                                               for _ in iter(stop.is_set, True)], daemon=True)
    spinner.start()
    try:
        summary, rows = launch(LaunchConfig(
            params=str(params), scenario=str(_short(tmp_path, 6.0)), clock='realtime',
            quiet=True, wall_timeout_s=RUN_TIMEOUT_S))
    finally:
        stop.set()
        spinner.join(timeout=5)
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
    assert pubs, 'the intruder never joined'
    g = summary['graph']
    assert (g['end_kind'], g['exit_code']) == ('foreign', 6), g['end_reason']
    f = g['failure']
    assert f['topic'] == thrust and f['publishers'] == ['/intruder']
    # the observer reads the thrust (eq. (12)'s input) and refuses it: it computes with a held
    # command once later odometries are in, so the run's last steps can never complete
    assert 'dac_observer' in f['refused_by'] and 'simulator' in f['refused_by']
    assert g['end_reason'].startswith(f'foreign publisher on {thrust}: /intruder, refused by ')
    assert f['stalled_step_s'] >= 1.0 and rows and rows[-1]['t_s'] < f['stalled_step_s']


def test_a_full_disk_during_recording_ends_the_run_with_its_own_code(tmp_path: Path) -> None:
    def small_files() -> None:
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails: EFBIG
        resource.setrlimit(resource.RLIMIT_FSIZE, (100_000, 100_000))
    bag, out = tmp_path / 'run.mcap', tmp_path / 'summary.json'
    proc = subprocess.run(
        [sys.executable, '-m', 'rover_bringup.launcher', '--scenario', str(_short(tmp_path, 60)),
         '--record', str(bag), '--json', str(out)], preexec_fn=small_files,
        env=dict(os.environ), capture_output=True, text=True, timeout=RUN_TIMEOUT_S)
    assert proc.returncode == 7, proc.stdout[-2000:] + proc.stderr[-2000:]
    lines = [x for x in proc.stderr.splitlines() if 'recording failed' in x]
    assert len(lines) == 1 and f'cannot write to {bag}: File too large' in lines[0], lines
    rec = json.loads(out.read_text())['recording']
    assert rec['write_error'] == f'cannot write to {bag}: File too large'
    assert rec['total_recorded'] > 100, rec  # the chunks before the limit: what survives
    recovered = subprocess.run([sys.executable, '-m', 'rover_bag', str(bag), '--recover'],
                               capture_output=True, text=True, timeout=120)
    assert f"Messages:     {rec['total_recorded']}" in recovered.stdout, recovered.stdout
