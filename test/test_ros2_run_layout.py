"""The colcon install is what ros2 run needs.

The colcon install is what `ros2 run` needs: executables at lib/<pkg>/<exe>, the ament index,
format-3 package.xml; each node executable, run with only the install's site-packages on
PYTHONPATH, says it is up and exits with code 0 on SIGINT.

Uses install/ when it is up to date with src/ (``make test`` builds it beside the tests, and
the tests wait for that build: test/support/build.py); otherwise the Makefile's colcon command
builds a fresh install into a temporary directory.
"""
from __future__ import annotations

import os
import signal
import subprocess
import threading
import time
import xml.etree.ElementTree as ET
from pathlib import Path
from typing import Iterator

import pytest
from support.build import wait_for_build

ROOT = Path(__file__).resolve().parent.parent
VENV = ROOT / '.venv'
PACKAGES = (
    'rover_bag',
    'rover_common',
    'rover_sim',
    'rover_observer',
    'rover_slam',
    'rover_guidance',
    'rover_control',
    'rover_bringup',
)
EXECUTABLES = {
    'rover_bag': ('bag',),
    'rover_sim': ('simulator', 'range_bearing_sensor'),
    'rover_observer': ('dac_observer',),
    'rover_slam': ('ekf_slam',),
    'rover_guidance': ('potential_guidance',),
    'rover_control': ('di_controller',),
    'rover_bringup': ('launch_graph', 'headless_run', 'record', 'play', 'figures'),
}
NODES = {  # executable -> node name
    'simulator': 'simulator',
    'range_bearing_sensor': 'range_bearing_sensor',
    'dac_observer': 'dac_observer',
    'ekf_slam': 'ekf_slam',
    'potential_guidance': 'potential_guidance',
    'di_controller': 'di_controller',
}
PKG_OF = {exe: pkg for pkg, exes in EXECUTABLES.items() for exe in exes}
UP_TIMEOUT_S = 60.0
# Bound on a clean exit after SIGINT: a hang guard, not a timing claim. Six nodes tearing down
# their DDS participants at once took longer than 6 s once in a full suite (potential_guidance),
# and never in 27 runs of this test alone, idle or next to 2 CPU hogs.
STOP_TIMEOUT_S = 30.0


def _stale(install: Path) -> bool:
    stamp = install / '.stamp'
    if not stamp.is_file():
        return True
    built = stamp.stat().st_mtime
    return any(p.stat().st_mtime > built for p in (ROOT / 'src').rglob('*')
               if p.is_file() and '__pycache__' not in p.parts)


@pytest.fixture(scope='module')
def install(tmp_path_factory: pytest.TempPathFactory) -> Path:
    wait_for_build()  # make test builds install/ beside the tests
    here = ROOT / 'install'
    if here.is_dir() and not _stale(here):
        return here
    tmp = tmp_path_factory.mktemp('colcon')
    env = {**os.environ, 'PATH': f'{VENV / "bin"}:{os.environ.get("PATH", "")}'}
    proc = subprocess.run([str(VENV / 'bin' / 'colcon'), '--log-base', str(tmp / 'log'), 'build',
                           '--base-paths', str(ROOT / 'src'), '--build-base', str(tmp / 'build'),
                           '--install-base', str(tmp / 'install'), '--merge-install'],
                          cwd=tmp, env=env, capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, f'colcon build failed:\n{proc.stdout}\n{proc.stderr}'
    return tmp / 'install'


def _site_packages(install: Path) -> Path:
    found = sorted(install.glob('lib/python3*/site-packages'))
    assert len(found) == 1, f'expected one site-packages under {install}/lib, found {found}'
    return found[0]


@pytest.mark.parametrize('exe', list(PKG_OF))
def test_executable_installed(install: Path, exe: str) -> None:
    path = install / 'lib' / PKG_OF[exe] / exe
    assert path.is_file(), f'{path} missing'
    assert os.access(path, os.X_OK), f'{path} is not executable'


@pytest.mark.parametrize('pkg', PACKAGES)
def test_ament_index_lists_package(install: Path, pkg: str) -> None:
    assert (install / 'share' / 'ament_index' / 'resource_index' / 'packages' / pkg).is_file()
    assert (install / 'share' / pkg / 'package.xml').is_file()
    assert (_site_packages(install) / pkg / '__init__.py').is_file()


@pytest.mark.parametrize('pkg', PACKAGES)
def test_package_xml_is_format_3(install: Path, pkg: str) -> None:
    for path in (ROOT / 'src' / pkg / 'package.xml', install / 'share' / pkg / 'package.xml'):
        root = ET.parse(path).getroot()
        assert root.tag == 'package' and root.get('format') == '3', (
            f'{path}: format {root.get("format")!r}'
        )
        assert root.findtext('name') == pkg
        assert root.findtext('export/build_type') == 'ament_python'


class _Proc:
    def __init__(self, cmd: list[str], env: dict[str, str]) -> None:
        self.popen = subprocess.Popen(
            cmd,
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.STDOUT,
            text=True,
            start_new_session=True,
        )
        self.lines: list[str] = []
        self.changed = threading.Condition()
        self.reader = threading.Thread(target=self._read, daemon=True)
        self.reader.start()

    def _read(self) -> None:
        for line in iter(self.popen.stdout.readline, ''):  # type: ignore[union-attr]
            with self.changed:
                self.lines.append(line)
                self.changed.notify_all()
        with self.changed:
            self.changed.notify_all()

    def wait_for(self, text: str, deadline: float) -> bool:
        with self.changed:
            while not any(text in line for line in self.lines):
                left = deadline - time.monotonic()
                if left <= 0 or (self.popen.poll() is not None and not self.reader.is_alive()):
                    return any(text in line for line in self.lines)
                self.changed.wait(timeout=min(left, 0.5))
            return True

    @property
    def output(self) -> str:
        with self.changed:
            return ''.join(self.lines)


@pytest.fixture(scope='module')
def node_runs(install: Path) -> Iterator[dict[str, dict[str, object]]]:
    """All six node executables at once (a live graph): up, then SIGINT; results per executable."""
    env = {k: v for k, v in os.environ.items() if k != 'PYTHONPATH'}
    env.update(PYTHONPATH=str(_site_packages(install)), AMENT_PREFIX_PATH=f'{install}:{VENV}',
               PYTHONDONTWRITEBYTECODE='1')
    procs: dict[str, _Proc] = {}
    results: dict[str, dict[str, object]] = {}
    try:
        for exe in NODES:
            procs[exe] = _Proc([str(install / 'lib' / PKG_OF[exe] / exe)], env)
        deadline = time.monotonic() + UP_TIMEOUT_S
        for exe, p in procs.items():
            results[exe] = {'up': p.wait_for(f'{NODES[exe]} is up', deadline)}
        for exe, p in procs.items():
            results[exe]['alive_before_sigint'] = p.popen.poll() is None
            p.popen.send_signal(signal.SIGINT)
        sent = time.monotonic()
        for exe, p in procs.items():
            try:
                results[exe]['rc'] = p.popen.wait(
                    timeout=max(0.1, sent + STOP_TIMEOUT_S - time.monotonic())
                )
            except subprocess.TimeoutExpired:
                results[exe]['rc'] = None
            results[exe]['stop_s'] = time.monotonic() - sent
        for exe, p in procs.items():
            p.reader.join(timeout=2.0)
            results[exe]['output'] = p.output
        yield results
    finally:
        for p in procs.values():
            if p.popen.poll() is None:
                os.killpg(p.popen.pid, signal.SIGKILL)
                p.popen.wait(timeout=10)


@pytest.mark.parametrize('exe', list(NODES))
def test_node_executable_up_and_clean_exit_on_sigint(
    node_runs: dict[str, dict[str, object]], exe: str
) -> None:
    r = node_runs[exe]
    out = r['output']
    assert r['up'], f'{exe}: no "{NODES[exe]} is up" within {UP_TIMEOUT_S} s:\n{out}'
    assert r['alive_before_sigint'], f'{exe} exited before SIGINT:\n{out}'
    assert r['rc'] == 0, f'{exe}: exit code {r["rc"]} ({r["stop_s"]:.1f} s after SIGINT):\n{out}'
    assert 'Traceback' not in out and '[FATAL]' not in out, out  # type: ignore[operator]


# -- the six nodes by hand, as the README's "Running the nodes" starts them ---------------------
PARAMS_FILE = ROOT / 'src' / 'rover_bringup' / 'config' / 'params.yaml'
SCENARIO_FILE = ROOT / 'src' / 'rover_bringup' / 'config' / 'scenario_paper.yaml'
RUN_TIMEOUT_S = 300.0  # a bound on the whole paper run (it takes about 25 s here), not a claim


def test_six_nodes_by_hand_run_to_the_goal_as_headless(install: Path) -> None:
    """Six executables, only the README's arguments: the paper run ends at the goal, exit 0.

    The simulator ends the run itself (``end_run``) on the step the headless runner ends it,
    and its last true pose, read by a plain subscriber here, equals the headless one bit for
    bit. The other five stay up until SIGINT, then exit 0.
    """
    import rclpy
    from geometry_msgs.msg import PoseStamped
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor

    from rover_bringup.config import resolve_all
    from rover_bringup.runner import run

    reference = run(resolve_all(str(PARAMS_FILE), str(SCENARIO_FILE), {}))
    last = reference.rows[-1]
    last_ns = round(last['t_s'] * 1e9)
    env = {k: v for k, v in os.environ.items() if k != 'PYTHONPATH'}
    env.update(PYTHONPATH=str(_site_packages(install)), AMENT_PREFIX_PATH=f'{install}:{VENV}',
               PYTHONDONTWRITEBYTECODE='1')
    args = ['--ros-args', '--params-file', str(PARAMS_FILE),
            '-p', f'scenario_file:={SCENARIO_FILE}']
    ctx = Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node('truth_watcher', context=ctx)
    truth: list[tuple[int, float, float]] = []
    node.create_subscription(
        PoseStamped, '/rover/ground_truth',
        lambda m: truth.append((m.header.stamp.sec * 10**9 + m.header.stamp.nanosec,
                                m.pose.position.x, m.pose.position.y)), 1000)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(node)
    procs: dict[str, _Proc] = {}
    try:
        for exe in NODES:
            procs[exe] = _Proc([str(install / 'lib' / PKG_OF[exe] / exe), *args], env)
        sim = procs['simulator'].popen
        deadline = time.monotonic() + RUN_TIMEOUT_S
        while sim.poll() is None and time.monotonic() < deadline:
            executor.spin_once(timeout_sec=0.05)
        # what is already queued or on its way (the simulator waited for its acks)
        end = time.monotonic() + 5.0
        while time.monotonic() < end and (not truth or max(truth)[0] < last_ns):
            executor.spin_once(timeout_sec=0.05)
        sim_out = procs['simulator'].output
        assert sim.poll() == 0, f'simulator: exit {sim.poll()} (run not over in time?):\n{sim_out}'
        t_end = last['t_s']
        goal = reference.summary['goal_reached_time_s']
        assert f'run ended at t={t_end:.2f} s, goal: goal reached at t={goal:.2f} s' in sim_out, \
            sim_out
        assert 'start barrier incomplete' not in sim_out and 'no command for' not in sim_out
        others = {exe: p for exe, p in procs.items() if exe != 'simulator'}
        assert all(p.popen.poll() is None for p in others.values()), 'a node exited early'
        stamp, x, y = max(truth)
        assert stamp * 1e-9 == pytest.approx(t_end, abs=1e-9)
        assert (x, y) == (last['x_m'], last['y_m'])
        for p in others.values():
            p.popen.send_signal(signal.SIGINT)
        for exe, p in others.items():
            assert p.popen.wait(timeout=STOP_TIMEOUT_S) == 0, f'{exe}:\n{p.output}'
    finally:
        for p in procs.values():
            if p.popen.poll() is None:
                os.killpg(p.popen.pid, signal.SIGKILL)
                p.popen.wait(timeout=10)
        executor.shutdown()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
