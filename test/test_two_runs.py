"""One run, one graph: two launchers at once on one machine, no ROS_DOMAIN_ID set.

Each claims a domain of its own (rover_bringup.domain), so both runs are correct and
identical to each other, and each records its domain in the summary.
"""
from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent
SHORT = """scenario:
  name: two_runs
  seed: 3
  duration_s: 9.0
  start: [1.0, 3.0, 0.0]
  goal: [9.0, 1.0]
  rough_regions: []
  landmarks: [[2.0, 2.0], [3.0, 4.0]]
"""
RUN_TIMEOUT_S = 600  # a hang detector for two short runs on a loaded machine, not a claim


def test_two_lockstep_runs_at_once_get_two_domains_and_equal_results(tmp_path: Path) -> None:
    scenario = tmp_path / 'short.yaml'
    scenario.write_text(SHORT)
    env = {k: v for k, v in os.environ.items()
           if k not in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')}
    procs = []
    for name in ('a', 'b'):
        cmd = [sys.executable, '-m', 'rover_bringup.launcher', '--scenario', str(scenario),
               '--json', str(tmp_path / f'{name}.json'),
               '--trajectory', str(tmp_path / f'{name}.csv'), '--quiet']
        procs.append(subprocess.Popen(cmd, env=env, stdout=subprocess.PIPE,
                                      stderr=subprocess.STDOUT, text=True))
    outs = [p.communicate(timeout=RUN_TIMEOUT_S)[0] for p in procs]
    for p, out in zip(procs, outs):
        assert p.returncode == 1, out  # the short run ends by its duration, not the goal
    a, b = (json.loads((tmp_path / f'{n}.json').read_text()) for n in ('a', 'b'))
    da, db = a['graph']['ros_domain'], b['graph']['ros_domain']
    assert da['source'] == db['source'] == 'auto' and da['domain_id'] != db['domain_id']
    assert (tmp_path / 'a.csv').read_bytes() == (tmp_path / 'b.csv').read_bytes()
    assert not a['graph'].get('foreign_publishers') and not b['graph'].get('foreign_publishers')
