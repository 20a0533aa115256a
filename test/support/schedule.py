"""How ``pytest -n N --dist loadscope`` (pytest-xdist; ``make test``) shares the suite out.

A worker takes whole *scopes*: a test module, so that its module fixtures run once, or a
group of :data:`GROUPS`: the modules that share the session fixture ``run_bag`` (one
recording, not one per worker), and the campaign tests split in two (the fixed-seed campaign
and the CLI test that reads it apart from the engine and report tests, so that the two halves
can run on both workers at once).
The scopes go out longest first (:data:`LONGEST`, by ``--durations`` and CPU time measured on
the 2-core machine), so that no long one starts last; the others follow in file order. Without
xdist none of this applies: test/conftest.py only reorders in a worker.
"""
from __future__ import annotations

# A module, or a test (module::function, all its parameters), -> the scope it runs in.
GROUPS: dict[str, str] = {
    'test_figures.py': 'run_bag',
    'test_live_replay.py': 'run_bag',
    'test_offline_replay.py': 'run_bag',
    'test_campaign.py::test_fixed_seed_campaign_succeeds_by_truth': 'fixed_campaign',
    'test_campaign.py::test_cli_writes_scenarios_rows_report_and_reruns': 'fixed_campaign',
    'test_campaign.py::test_fixed_seed_campaign_slam_is_consistent_without_duplicates':
        'fixed_campaign',
}

# The longest scopes, longest first (wall seconds of the whole suite's --durations under load,
# 2026-12-17, after issue 17's test cuts: run_bag 150, fixed_campaign 75, test_faults_pauses 62,
# ... test_bag_hostile 19), except that the fixed-seed campaign (a pool of 2 processes: CPU
# for both cores) goes out first, beside the real-time runs of test_faults_pauses.py and
# test_trust_runs.py (which mostly wait), and run_bag after them; test_ros2_run_layout.py reads
# the colcon install that `make test` builds beside the first scopes (test/support/build.py), so
# it goes out once they are under way. Every scope after these takes under 13 s, so the worker
# that ends first waits at most that long for the others.
LONGEST: tuple[str, ...] = (
    'fixed_campaign',
    'test_faults_pauses.py',
    'test_trust_runs.py',
    'run_bag',
    'test_closed_loop.py',
    'test_faults_supervision.py',
    'test_headless_stream.py',
    'test_ros2_run_layout.py',
    'test_launcher_options.py',
    'test_faults_inputs.py',
    'test_namespaces.py',
    'test_graph.py',
    'test_foxglove_faults.py',
    'test_bag_dir.py',
    'test_foxglove_bridge.py',
    'test_ekf_slam.py',
    'test_campaign.py',
    'test_issue17.py',
    'test_bag_hostile.py',
)


def scope_of(nodeid: str) -> str:
    """Return the scope of the test ``nodeid`` (``test/test_x.py::test_y[param]``)."""
    path, _, rest = nodeid.partition('::')
    module = path.rsplit('/', 1)[-1]
    function = rest.split('[', 1)[0]
    return GROUPS.get(f'{module}::{function}') or GROUPS.get(module) or module


def rank(nodeid: str) -> int:
    """Return where the scope of ``nodeid`` goes out (a sort key: the longest first)."""
    scope = scope_of(nodeid)
    return LONGEST.index(scope) if scope in LONGEST else len(LONGEST)
