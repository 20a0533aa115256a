"""Fault matrix: run every fault of issues 9 and 15 and print what happened.

    python bench/faults.py [--only NAME ...] [--json rows.json]

Each row: the fault, the outcome, the exit code, the messages lost (published minus recorded,
summed over the graph topics, from the launcher's JSON; for a SIGKILLed launcher, what
`--recover` reads back), the one-line message (how the run ended, or the last stderr line of
a command that refused its input) and the row's wall time. Runs one fault at a time (2-core
machine; the two-runs rows run two launchers at once); the whole matrix takes about 20
minutes. The results table, with the test of `make test` that covers each row, is in
docs/trust.md ("The fault matrix").

Issue 9: killed, stalled and signalled nodes and launchers, bad scenarios, a damaged bag, a
future-stamped detection array. The real-time pauses (ekf_slam or the simulator SIGSTOPped
0.2, 0.5, 1 or 2 s, then SIGCONTed) report the steps the monitor gave up, its longest wait for
a step, the late commands and the simulator's overruns; test_faults_pauses.py runs the 2 s
ones.

Issue 15: two runs at once, intruders on /control/thrust and /clock, the wall timeout in
every executor, out-of-bounds run lengths, full disks (a 2 MiB tmpfs mounted here when we
may, as root; else RLIMIT_FSIZE), hostile files crafted here, small (test/support/hostile.py:
zstd and CRC-0 bombs, billion laughs, metadata.yaml pointing outside its bag), more landmarks
in view than ``max_detections_per_scan``, stuck and resetting Foxglove clients
(test/support/foxglove_clients.py). Peak memory of a command is its VmHWM, polled.

The launcher-process helpers (LaunchProcess, node_pids, alive, scenario_file,
dense_scenario) are test/support/processes.py's, shared with test/test_faults_*.py.
"""
from __future__ import annotations

import argparse
import json
import os
import random
import signal
import subprocess
import sys
import tempfile
import threading
import time
from pathlib import Path
from typing import Any, Callable, Sequence

import yaml

from rover_common import graph
from rover_common.run_end import EXIT_CODES

ROOT = Path(__file__).resolve().parent.parent
CONFIG = ROOT / 'src' / 'rover_bringup' / 'config'
sys.path.insert(0, str(ROOT / 'test'))  # test/support: the harnesses the tests use too
from support.processes import LaunchProcess, alive, node_pids, scenario_file  # noqa: E402
CLOCK = graph.default_name('clock')
DETECTIONS = graph.default_name('landmark_detections')
READY = graph.default_name('ready')


def lost(summary: dict[str, Any] | None) -> int | None:
    """Messages of running nodes lost by the recording (published minus recorded), or None.

    A killed node's last messages the bag misses are reported apart (``lost_from_failed_node``).
    """
    if not summary or 'recording' not in summary:
        return None
    return summary['recording'].get('lost')


def recovered_count(bag: Path) -> tuple[int, str]:
    """(messages ``--recover`` reads from ``bag``, why its reading stopped)."""
    from rover_bag import open_bag
    with open_bag(bag, recover=True) as b:
        return b.info.message_count, b.info.stop_reason or ''


# -- faults ---------------------------------------------------------------------------------
Row = dict[str, Any]


def _fault_mid_run(tmp: Path, act: Callable[[LaunchProcess], None], *, after_s: float,
                   extra: Sequence[str] = ()) -> tuple[int | None, str, Any, float] | None:
    """Run a long recorded many-process run; after step 0 and ``after_s`` more, ``act``.

    Returns the launcher's (exit code, output, summary, seconds from the act to its exit),
    or None when the run never started. The launcher is killed if it is still up.
    """
    lp = LaunchProcess(['--processes', 'many', *extra, '--record', str(tmp / 'run.mcap'),
                        '--scenario', str(scenario_file(tmp / 's.yaml', 400.0))], tmp)
    try:
        if not lp.wait_progress():
            return None
        time.sleep(after_s)
        act(lp)
        t0 = time.monotonic()
        rc, out, s = lp.finish()
        return rc, out, s, time.monotonic() - t0
    finally:
        lp.kill()


def _signal_node(node: str, sig: int) -> Callable[[LaunchProcess], None]:
    return lambda lp: os.kill(node_pids(lp.proc.pid)[node], sig)


def fault_kill_node(tmp: Path, node: str, after_s: float = 4.0) -> Row:
    """SIGKILL ``node`` mid-run: how the launcher ends, stops and closes the bag."""
    got = _fault_mid_run(tmp, _signal_node(node, signal.SIGKILL), after_s=after_s)
    if got is None:
        return {'outcome': 'never started'}
    rc, _out, s, took = got
    reason = s['graph']['end_reason'] if s else '?'
    topics = s['recording']['topics'] if s else {}
    stop_s = s['graph'].get('stop_s') if s else None
    stop_text = f'{stop_s:.1f}' if stop_s is not None else '?'
    return {'outcome': f'{reason}; graph stopped and bag closed {stop_text} s after '
                       f'the death was seen, launcher exited {took:.1f} s after the kill; '
                       f'{len(topics)} topics in the bag'
                       + (f"; {s['recording']['lost_from_failed_node']} of the killed node's "
                          f'last messages not recorded'
                          if s and s['recording'].get('lost_from_failed_node') else ''),
            'exit_code': rc, 'lost': lost(s), 'summary': s, 'took_s': took}


def fault_stop_node(tmp: Path, node: str, stall_s: float = 3.0) -> Row:
    """SIGSTOP ``node`` mid-run: the stall is seen within the stall timeout."""
    got = _fault_mid_run(tmp, _signal_node(node, signal.SIGSTOP), after_s=2.0,
                         extra=('--stall-timeout', str(stall_s)))
    if got is None:
        return {'outcome': 'never started'}
    rc, _out, s, took = got
    reason = s['graph']['end_reason'] if s else '?'
    return {'outcome': f'{reason}; exited {took:.1f} s after SIGSTOP', 'exit_code': rc,
            'lost': lost(s), 'summary': s, 'took_s': took}


def _stamps(bag: Path, recover: bool) -> dict[str, list[int]]:
    """Header stamps (ns) per topic, read from the CDR bytes (every graph type starts with one)."""
    import struct
    from rover_bag import open_bag
    out: dict[str, list[int]] = {}
    with open_bag(bag, recover=recover) as b:
        for m in b.messages():
            if m.topic.startswith(READY) or len(m.data) < 12:
                continue
            sec, nsec = struct.unpack_from('<iI', m.data, 4)
            out.setdefault(m.topic, []).append(sec * 1_000_000_000 + nsec)
    return out


def fault_kill_launcher(tmp: Path) -> Row:
    """SIGKILL the launcher and count what its recorder lost.

    SIGKILL the launcher; a stand-alone recorder_node (not killed) is the witness of what was
    published, so the tail the launcher's recorder lost is counted.
    """
    from rover_bringup.domain import claim_domain
    bag = tmp / 'run.mcap'
    witness_bag = tmp / 'witness.mcap'
    claim = claim_domain()  # the witness must be on the launcher's (private) domain
    witness = subprocess.Popen([sys.executable, '-m', 'rover_bringup.recorder_node',
                                '-o', str(witness_bag), '--all', '--discovery-period', '0.05',
                                '--ros-args', '-r', '__node:=witness_recorder'],
                               cwd=str(ROOT), env={**os.environ,
                                                   'ROS_DOMAIN_ID': str(claim.domain_id)},
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    lp = LaunchProcess(['--processes', 'many', '--record', str(bag),
                        '--wait-for', 'witness_recorder', '--domain', str(claim.domain_id),
                        '--scenario', str(scenario_file(tmp / 's.yaml', 400.0))], tmp)
    pids: list[int] = []
    try:
        if not lp.wait_progress():
            return {'outcome': 'never started'}
        time.sleep(3.0)
        pids = list(node_pids(lp.proc.pid).values())
        os.kill(lp.proc.pid, signal.SIGKILL)
        lp.proc.wait(timeout=10)
        time.sleep(3.0)
        orphans = [p for p in pids if alive(p)]
        lp.remove_tmp()
    finally:
        for p in pids:
            if alive(p):
                os.kill(p, signal.SIGKILL)
        lp.kill()
        witness.send_signal(signal.SIGINT)
        witness.wait(timeout=30)
        claim.release()
    n, why = recovered_count(bag)
    got, ref = _stamps(bag, True), _stamps(witness_bag, False)
    tail = 0
    for topic, stamps in ref.items():
        newest = max(got.get(topic, [-1]))
        tail += sum(1 for t in stamps if t > newest)
    ref_last = max(ref.get(CLOCK, [0]))
    got_last = max(got.get(CLOCK, [0]))
    lag_steps = (ref_last - got_last) / 90_000_000
    return {'outcome': f'{len(orphans)} of {len(pids)} children alive 3 s later; '
                       f'--recover reads {n} '
                       f'messages; the recovered bag ends {lag_steps:.0f} steps (sim '
                       f'{(ref_last - got_last) * 1e-9:.2f} s) before the last published one '
                       f'(the recorder flushes every 1 s of wall time)',
            'exit_code': -signal.SIGKILL, 'lost': tail, 'orphans': orphans, 'recovered': n}


def fault_signal_launcher(tmp: Path, sig: int) -> Row:
    """Send ``sig`` to the launcher mid-run: a clean, interrupted end."""
    got = _fault_mid_run(tmp, lambda lp: os.kill(lp.proc.pid, sig), after_s=2.0)
    if got is None:
        return {'outcome': 'never started'}
    rc, _out, s, took = got
    reason = s['graph']['end_reason'] if s else '?'
    return {'outcome': f'{reason}; exited {took:.1f} s after the signal', 'exit_code': rc,
            'lost': lost(s), 'summary': s, 'took_s': took}


def fault_clean_run(tmp: Path, processes: str = 'many', duration_s: float = 30.0) -> Row:
    """Run a clean recorded run: nothing lost."""
    lp = LaunchProcess(['--processes', processes, '--record', str(tmp / 'run.mcap'), '--scenario',
                        str(scenario_file(tmp / 's.yaml', duration_s))], tmp)
    rc, out, s = lp.finish(timeout_s=300.0)
    return {'outcome': s['graph']['end_reason'] if s else '?', 'exit_code': rc, 'lost': lost(s),
            'summary': s}


def fault_clean_run_loaded(tmp: Path, hogs: int = 2) -> Row:
    """Run a clean recorded run next to ``hogs`` busy-looping processes."""
    procs = [subprocess.Popen([sys.executable, '-c', 'while True: pass']) for _ in range(hogs)]
    try:
        row = fault_clean_run(tmp)
    finally:
        for p in procs:
            p.kill()
            p.wait()
    s = row.get('summary') or {}
    rec = s.get('recording', {})
    first = rec.get('topics', {}).get(CLOCK, {})
    row['outcome'] = (f"{row['outcome']} with {hogs} CPU hogs; recorded "
                      f"{rec.get('total_recorded')} messages, "
                      f"/clock {first.get('recorded')} of {first.get('published')}")
    return row


def fault_config(tmp: Path, kind: str) -> Row:
    """Launch with a bad scenario file of ``kind``: one error line, exit code 2."""
    scen = tmp / 'bad.yaml'
    doc = yaml.safe_load((CONFIG / 'scenario_paper.yaml').read_text())
    if kind == 'no goal':
        del doc['scenario']['goal']
        scen.write_text(yaml.safe_dump(doc))
    elif kind == 'YAML syntax error':
        scen.write_text('scenario:\n  name: x\n  goal: [7.0, 4.0\n  seed: 1\n')
    elif kind == 'undecodable file':
        scen.write_bytes(b'scenario:\n  name: \xff\xfe\x00bad\n')
    proc = subprocess.run([sys.executable, '-m', 'rover_bringup.launcher', '--quiet',
                           '--scenario', str(scen)],
                          capture_output=True, text=True, cwd=str(ROOT), timeout=120)
    err = [x for x in proc.stderr.splitlines() if x.strip()]
    return {'outcome': (err[-1] if err else '(no message)').replace(str(tmp) + '/', ''),
            'exit_code': proc.returncode, 'lost': None, 'stderr_lines': len(err)}


def fault_damaged_bag(tmp: Path, flips: int = 20) -> Row:
    """Flip ``flips`` bytes of the paper bag; what ``--recover`` reads back."""
    src = ROOT / 'bags' / 'reference' / 'paper_run.mcap'
    data = bytearray(src.read_bytes())
    rng = random.Random(9)
    hits = []
    for _ in range(flips):
        i = rng.randrange(1000, len(data) - 1000)
        data[i] ^= 0xFF
        hits.append(i)
    from mcap.reader import make_reader
    with open(src, 'rb') as f:
        chunks = make_reader(f).get_summary().chunk_indexes  # type: ignore[union-attr]
    damaged = sum(1 for c in chunks
                  if any(c.chunk_start_offset <= i < c.chunk_start_offset + c.chunk_length
                         for i in hits))
    bag = tmp / 'damaged.mcap'
    bag.write_bytes(bytes(data))
    from rover_bag import open_bag
    with open_bag(src) as b:
        total = b.info.message_count
    n, why = recovered_count(bag)
    return {'outcome': f'--recover reads {n} of {total} messages '
                       f'({damaged} of {len(chunks)} chunks '
                       f'damaged and skipped)', 'exit_code': None,
            'lost': total - n, 'recovered': n, 'total': total}


def _inject_future_detections(stop: threading.Event, sent: list[int], domain_id: int) -> None:
    """Own context: at clock step 100 publish a 10000-point PoseArray stamped at step 105."""
    import rclpy
    from geometry_msgs.msg import Pose, PoseArray
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock
    from rover_common import codec
    from rover_common.ros import CLOCK_QOS, STEP_QOS, ReadyAnnouncer, all_matched, writers_matched
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    node = rclpy.create_node('fault_injector', context=ctx)
    pub = node.create_publisher(PoseArray, DETECTIONS, STEP_QOS)
    dt = 90_000_000

    def on_clock(m: Clock) -> None:
        if not sent and codec.stamp_to_ns(m.clock.sec, m.clock.nanosec) >= 100 * dt:
            msg = PoseArray()
            msg.header.stamp.sec, msg.header.stamp.nanosec = codec.ns_to_stamp(105 * dt)
            msg.header.frame_id = 'base_link'
            for i in range(10000):
                q = Pose()
                q.position.x, q.position.y = 0.3 + (i % 50) * 0.05, 0.1 * (i % 7)
                q.orientation.w = 1.0
                msg.poses.append(q)
            pub.publish(msg)
            sent.append(1)
    node.create_subscription(Clock, CLOCK, on_clock, CLOCK_QOS)
    ReadyAnnouncer(node, 'fault_injector', lambda: all_matched(node.subscriptions)
                   and pub.get_subscription_count() >= 2 and writers_matched(node))
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    while not stop.is_set():
        ex.spin_once(timeout_sec=0.02)
    node.destroy_node()
    rclpy.try_shutdown(context=ctx)


def fault_future_detections(tmp: Path) -> Row:
    """Inject a future-stamped oversize detection array: dropped, the run unchanged."""
    scen = str(scenario_file(tmp / 's.yaml', 30.0))
    ref = LaunchProcess(['--quiet', '--scenario', scen, '--trajectory', str(tmp / 'ref.csv')], tmp)
    ref.finish(300.0)
    from rover_bringup.domain import claim_domain
    claim = claim_domain()  # the injector must be on the launcher's (private) domain
    stop, sent = threading.Event(), []
    th = threading.Thread(target=_inject_future_detections, args=(stop, sent, claim.domain_id),
                          daemon=True)
    th.start()
    time.sleep(1.0)
    lp = LaunchProcess(['--quiet', '--record', str(tmp / 'run.mcap'), '--scenario', scen,
                        '--trajectory', str(tmp / 'faked.csv'), '--wait-for', 'fault_injector',
                        '--domain', str(claim.domain_id)], tmp)
    rc, out, s = lp.finish(300.0)
    stop.set()
    th.join(timeout=10)
    claim.release()
    n_ref, n_run, diff = _first_difference(tmp / 'ref.csv', tmp / 'faked.csv')
    kind = (s or {}).get('graph', {}).get('end_kind')
    same = ('bit-identical to the clean run' if diff is None and n_ref == n_run
            else f"the clean run's for all {n_run} of its steps" if diff is None
            else f'departs from the clean run at step {diff}')
    return {'outcome': f"{'sent' if sent else 'NOT sent'}; {kind} (the injector is a second "
                       f"publisher on {DETECTIONS}); trajectory {same}",
            'exit_code': rc, 'lost': lost(s), 'summary': s}


def fault_landmark_dropout(tmp: Path) -> Row:
    """Landmarks invisible 20-60 s: the run still reaches the goal."""
    doc = yaml.safe_load((CONFIG / 'scenario_paper.yaml').read_text())
    doc['scenario']['landmark_dropouts'] = [[20.0, 60.0]]
    scen = tmp / 'dropout.yaml'
    scen.write_text(yaml.safe_dump(doc))
    lp = LaunchProcess(['--quiet', '--scenario', str(scen)], tmp)
    rc, out, s = lp.finish(600.0)
    if not s:
        return {'outcome': 'no summary', 'exit_code': rc, 'lost': None}
    return {'outcome': f"landmarks invisible 20-60 s: {s['graph']['end_reason']}, goal at "
                       f"{s.get('goal_reached_time_s')} s, "
                       f"SLAM RMSE {s.get('slam_position_rmse_m', float('nan')):.3f} m",
            'exit_code': rc, 'lost': None, 'summary': s}


def fault_realtime_watchdog(tmp: Path) -> Row:
    """SIGSTOP ekf_slam in real time: the controller's watchdog commands zero thrust."""
    got = _fault_mid_run(tmp, _signal_node('ekf_slam', signal.SIGSTOP), after_s=3.0,
                         extra=('--clock', 'realtime'))
    if got is None:
        return {'outcome': 'never started'}
    rc, out, s, _took = got
    warned = out.count('watchdog: inputs are')
    return {'outcome': f"real time, ekf_slam stopped: controller warned {warned}x and "
                       f"commanded zero "
                       f"thrust; {s['graph']['end_reason'] if s else '?'}",
            'exit_code': rc, 'lost': lost(s), 'summary': s}


def wait_sim_time(t_s: float, timeout_s: float = 60.0, domain_id: int | None = None) -> bool:
    """Wait until the graph's /clock reaches ``t_s``; False after ``timeout_s`` of wall time.

    ``domain_id``: the run's ROS domain (default: the environment's).
    """
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock
    from rover_common.ros import CLOCK_SUB_QOS
    ctx = Context()
    rclpy.init(context=ctx, domain_id=domain_id)
    node = rclpy.create_node('fault_clock_watch', context=ctx)
    seen: list[float] = []
    node.create_subscription(Clock, CLOCK, lambda m: seen.append(
        m.clock.sec + m.clock.nanosec * 1e-9), CLOCK_SUB_QOS)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    deadline = time.monotonic() + timeout_s
    try:
        while not (seen and seen[-1] >= t_s) and time.monotonic() < deadline:
            ex.spin_once(timeout_sec=0.05)
        return bool(seen) and seen[-1] >= t_s
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)


def pause_node(lp: LaunchProcess, node: str, pause_s: float) -> None:
    """SIGSTOP ``node`` of a running launcher for ``pause_s`` of wall time, then SIGCONT it."""
    pid = node_pids(lp.proc.pid)[node]
    os.kill(pid, signal.SIGSTOP)
    try:
        time.sleep(pause_s)  # the fault itself: the node is paused this long
    finally:
        os.kill(pid, signal.SIGCONT)


def run_with_pause(tmp: Path, node: str, pause_s: float, duration_s: float = 12.0
                   ) -> tuple[int | None, str, dict[str, Any] | None]:
    """Pause ``node`` for ``pause_s`` at sim t = 2 s of a real-time, many-process run.

    Returns the launcher's (exit code, output, summary) once the run has ended.
    """
    from rover_bringup.domain import claim_domain
    claim = claim_domain()  # the clock watcher must be on the launcher's (private) domain
    lp = LaunchProcess(['--processes', 'many', '--clock', 'realtime',
                        '--domain', str(claim.domain_id),
                        '--scenario', str(scenario_file(tmp / 's.yaml', duration_s))], tmp)
    try:
        if not lp.wait_progress(120.0) or not wait_sim_time(2.0, domain_id=claim.domain_id):
            return None, ''.join(lp.lines), None
        pause_node(lp, node, pause_s)
        return lp.finish(duration_s + 120.0)
    finally:
        lp.kill()
        claim.release()


def fault_pause_realtime(tmp: Path, node: str, pause_s: float) -> Row:
    """SIGSTOP ``node`` for ``pause_s`` in real time: the run goes on to its end, reported."""
    rc, _out, s = run_with_pause(tmp, node, pause_s)
    if not s:
        return {'outcome': 'no summary', 'exit_code': rc, 'lost': None}
    g, sim = s['graph'], s['graph'].get('simulator') or {}
    return {'outcome': f"{g['end_reason']}; {g['steps_lost_by_monitor']} steps given up, "
                       f"longest wait for a step {g['longest_step_wait_s']:.2f} s, "
                       f"{sim.get('late_commands')} late commands, {sim.get('overruns')} "
                       f"overruns (longest gap {sim.get('longest_gap_s', 0.0):.2f} s)",
            'exit_code': rc, 'lost': None, 'summary': s}


# -- issue 15: other runs, intruders, limits, full disks, hostile files, viewers -------------
SHORT_S = 9.0  # the two-runs and intruder runs: 101 steps


def _strip_domain_env() -> dict[str, str]:
    """Return the environment without a ROS domain choice (a new user's shell: domain 0)."""
    return {k: v for k, v in os.environ.items()
            if k not in ('ROS_DOMAIN_ID', 'ROS_AUTOMATIC_DISCOVERY_RANGE')}


def _graph_message(s: dict[str, Any] | None, out: str = '') -> str:
    """Return a launcher run's one-line message: how it ended (what failed), or its last line."""
    if s and 'graph' in s:
        g = s['graph']
        msg = str(g.get('end_reason'))
        rec = s.get('recording') or {}
        if rec.get('write_error'):
            msg += f"; {rec['write_error']}"
        return msg
    lines = [x for x in out.splitlines() if x.strip()]
    return lines[-1].strip() if lines else ''


def run_cli(args: Sequence[str], *, timeout_s: float = 300.0,
            preexec_fn: Callable[[], None] | None = None,
            env: dict[str, str] | None = None) -> dict[str, Any]:
    """Run ``python ARGS``: exit code, stdout, stderr, last stderr line, peak RSS, wall time."""
    t0 = time.monotonic()
    proc = subprocess.Popen([sys.executable, *args], stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, cwd=str(ROOT),
                            preexec_fn=preexec_fn, env=env, start_new_session=True)
    got: dict[str, str] = {}
    readers = [threading.Thread(target=lambda k=k, f=f: got.__setitem__(k, f.read()), daemon=True)
               for k, f in (('out', proc.stdout), ('err', proc.stderr))]
    for r in readers:
        r.start()
    peak_kib = [0]

    def watch() -> None:
        # the child's own high-water mark (ru_maxrss would include this process's, via fork)
        while proc.poll() is None:
            try:
                for line in Path(f'/proc/{proc.pid}/status').read_text().splitlines():
                    if line.startswith('VmHWM:'):
                        peak_kib[0] = max(peak_kib[0], int(line.split()[1]))
            except (OSError, ValueError):
                pass
            time.sleep(0.02)
    watcher = threading.Thread(target=watch, daemon=True)
    watcher.start()
    try:
        proc.wait(timeout=timeout_s)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait()
    watcher.join(timeout=5)
    for r in readers:
        r.join(timeout=10)
    err = [x for x in got.get('err', '').splitlines() if x.strip()]
    return {'rc': proc.returncode, 'out': got.get('out', ''), 'err': got.get('err', ''),
            'last': err[-1].strip() if err else '', 'err_lines': len(err),
            'rss_mib': peak_kib[0] / 1024, 'wall_s': time.monotonic() - t0}


def _cli_row(what: str, r: dict[str, Any], **extra: Any) -> Row:
    """Return a row from one :func:`run_cli` result."""
    return {'outcome': f"{what}: {r['err_lines']} stderr line(s), peak RSS "
                       f"{r['rss_mib']:.0f} MiB, {r['wall_s']:.1f} s; "
                       f"{'TRACEBACK' if 'Traceback' in r['err'] else 'no traceback'}",
            'exit_code': r['rc'], 'lost': None, 'message': r['last'], **extra}


def fault_two_runs(tmp: Path, processes: str, same_domain: bool = False) -> Row:
    """Two lockstep launchers at once on one machine, nothing set in the environment.

    ``same_domain``: both forced onto one domain (``--domain N``): each must see the other's
    nodes as foreign and end at once, exit 6, naming them.
    """
    from rover_bringup.domain import claim_domain
    scen = str(scenario_file(tmp / 's.yaml', SHORT_S))
    ref = tmp / 'ref' / 'traj.csv'
    if same_domain:  # a run that ends normally must have the clean run's trajectory
        (tmp / 'ref').mkdir()
        LaunchProcess(['--quiet', '--processes', processes, '--scenario', scen,
                       '--trajectory', str(ref)], tmp / 'ref').finish(600.0)
    claim = claim_domain() if same_domain else None
    extra = ['--domain', str(claim.domain_id)] if claim else []
    procs = []
    try:
        for name in ('a', 'b'):
            (tmp / name).mkdir()
            procs.append(LaunchProcess(['--quiet', '--processes', processes, '--scenario', scen,
                                        '--trajectory', str(tmp / name / 'traj.csv'), *extra],
                                       tmp / name, env=_strip_domain_env()))
        got = [lp.finish(600.0) for lp in procs]
    finally:
        for lp in procs:
            lp.kill()
        if claim:
            claim.release()
    rcs = [g[0] for g in got]
    sums = [g[2] or {} for g in got]
    doms = [s.get('graph', {}).get('ros_domain', {}).get('domain_id') for s in sums]
    foreign = [s.get('graph', {}).get('foreign_publishers') or {} for s in sums]
    trajs = [tmp / n / 'traj.csv' for n in ('a', 'b')]
    same = all(t.exists() for t in trajs) and trajs[0].read_bytes() == trajs[1].read_bytes()
    named = sorted({who for f in foreign for v in f.values() for who in v})
    checks = ''
    if same_domain:  # a run that did not end as foreign: was it the clean run?
        for name, rc_, traj in zip('ab', rcs, trajs):
            if rc_ != EXIT_CODES['foreign']:
                n_ref, n_run, diff = _first_difference(ref, traj)
                checks += (f'; run {name} (exit {rc_}): trajectory '
                           + ('= the clean run' if diff is None and n_ref == n_run
                              else f'DIFFERS from the clean run at step {diff}'))
    else:
        checks = f"; trajectories bit-identical: {'yes' if same else 'NO'}"
    return {'outcome': f'domains {doms[0]} and {doms[1]}; exits {rcs[0]} and {rcs[1]}; '
                       + (f'foreign publishers named: {", ".join(named[:2])}'
                          + (f' and {len(named) - 2} more' if len(named) > 2 else '')
                          if named else 'no foreign publishers') + checks,
            'exit_code': rcs[0] if rcs[0] == rcs[1] else f'{rcs[0]}/{rcs[1]}', 'lost': None,
            'message': _graph_message(sums[0], got[0][1])}


class Intruder:
    """An intruder node on ``domain_id``, in a thread of its own.

    Once the run's /clock reaches ``start_s`` it publishes on ``topic`` at ``rate_hz``, as a
    ``ros2 topic pub -r 200`` started mid-run would.
    """

    def __init__(self, domain_id: int, topic: str, kind: str, rate_hz: float = 200.0,
                 start_s: float = 3.0) -> None:
        self.domain_id, self.topic, self.kind, self.rate_hz = domain_id, topic, kind, rate_hz
        self.start_s = start_s
        self.sent = 0
        self.started_at_s: float | None = None  # the run's sim time when it began publishing
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, daemon=True)

    def __enter__(self) -> 'Intruder':
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(timeout=10.0)

    def _message(self) -> Any:
        if self.kind == 'thrust':  # the issue's `ros2 topic pub /control/thrust` (0.6 N)
            from geometry_msgs.msg import WrenchStamped
            m = WrenchStamped()
            m.header.frame_id = 'base_link'
            m.wrench.force.x = 0.6
            return m
        from rosgraph_msgs.msg import Clock  # a stale clock: always t = 0
        return Clock()

    def _run(self) -> None:
        from rosgraph_msgs.msg import Clock
        from support.bag_fixtures import ros_test_env

        from rover_common.ros import CLOCK_QOS, CLOCK_SUB_QOS
        msg = self._message()
        with ros_test_env(domain_id=self.domain_id) as env:
            node = env.node('intruder')
            now: list[float] = [0.0]
            node.create_subscription(Clock, CLOCK, lambda m: now.__setitem__(
                0, m.clock.sec + m.clock.nanosec * 1e-9), CLOCK_SUB_QOS)
            while not self._stop.is_set() and now[0] < self.start_s:
                env.executor.spin_once(timeout_sec=0.01)
            if self._stop.is_set():
                return
            self.started_at_s = now[0]
            pub = node.create_publisher(type(msg), self.topic,
                                        CLOCK_QOS if self.kind == 'clock' else 10)
            period, next_t = 1.0 / self.rate_hz, time.monotonic()
            while not self._stop.is_set():
                env.executor.spin_once(timeout_sec=0.0)
                pub.publish(msg)
                self.sent += 1
                next_t += period
                self._stop.wait(max(0.0, next_t - time.monotonic()))


def _first_difference(a: Path, b: Path) -> tuple[int, int, int | None]:
    """(rows of a, rows of b, index of the first row that differs, None if one is a prefix)."""
    ra = a.read_text().splitlines() if a.exists() else []
    rb = b.read_text().splitlines() if b.exists() else []
    for i, (x, y) in enumerate(zip(ra, rb)):
        if x != y:
            return len(ra) - 1, len(rb) - 1, i - 1  # header row excluded
    return len(ra) - 1, len(rb) - 1, None


def fault_intruder(tmp: Path, kind: str, clock: str = 'lockstep', refuse: bool = False) -> Row:
    """Start a foreign publisher of ``kind`` (thrust or clock) on the run's domain mid-run.

    Lockstep: the run must end with exit 6 naming it, and the trajectory up to its end is
    compared with a clean run's (a step that differs took a foreign message). Real time: the
    run goes on; the intruder and the messages taken meanwhile are reported. Real time with
    ``foreign_publishers: refuse``: the observer refuses the thrust, its steps cannot
    complete, and after the stall timeout the run ends as foreign (exit 6), naming both.
    """
    from rover_bringup.domain import claim_domain
    topic = CLOCK if kind == 'clock' else graph.default_name('thrust')
    duration = 40.0 if clock == 'lockstep' else 8.0
    scen = str(scenario_file(tmp / 's.yaml', duration))
    base = ['--quiet', '--clock', clock, '--scenario', scen]
    if refuse:
        params = tmp / 'params.yaml'
        params.write_text((CONFIG / 'params.yaml').read_text().replace(
            'foreign_publishers: report', 'foreign_publishers: refuse'))
        base += ['--params', str(params)]
    ref = tmp / 'ref.csv'
    if clock == 'lockstep':
        (tmp / 'ref').mkdir()
        LaunchProcess([*base, '--trajectory', str(ref)], tmp / 'ref').finish(600.0)
    claim = claim_domain()
    try:
        with Intruder(claim.domain_id, topic, kind) as intruder:
            lp = LaunchProcess([*base, '--domain', str(claim.domain_id),
                                '--trajectory', str(tmp / 'run.csv')], tmp)
            try:
                rc, out, s = lp.finish(600.0)
            finally:
                lp.kill()
            sent, began = intruder.sent, intruder.started_at_s
    finally:
        claim.release()
    g = (s or {}).get('graph', {})
    sim = g.get('simulator') or {}
    text = (f"intruder from sim t={began if began is None else round(began, 2)} s, {sent} "
            f"messages sent; {g.get('end_kind')} at sim {(s or {}).get('sim_time_s')} s; "
            f"named {g.get('foreign_publishers') or 'nobody'}")
    if clock == 'lockstep':
        n_ref, n_run, diff = _first_difference(ref, tmp / 'run.csv')
        text += (f'; trajectory = the clean run\'s for all {n_run} steps it has' if diff is None
                 else f'; trajectory departs from the clean run at step {diff} of {n_run}')
    else:
        text += (f"; simulator counted {sim.get('foreign_messages') or 0} foreign messages, "
                 f"{sim.get('late_commands')} late commands")
    return {'outcome': text, 'exit_code': rc, 'lost': None, 'message': _graph_message(s, out)}


def _node_stats(s: dict[str, Any] | None) -> list[dict[str, Any]]:
    """Every node's stats dict found in the summary (the simulator's, and the others')."""
    found: list[dict[str, Any]] = []

    def walk(v: Any) -> None:
        if isinstance(v, dict):
            if 'foreign_messages' in v:
                found.append(v)
            else:
                for x in v.values():
                    walk(x)
    walk((s or {}).get('graph', {}))
    return found


def fault_wall_timeout(tmp: Path, extra: Sequence[str], timeout_s: float = 3.0) -> Row:
    """``--wall-timeout`` on a long run: exit 5, soon after the limit."""
    lp = LaunchProcess(['--quiet', '--wall-timeout', str(timeout_s), *extra,
                        '--scenario', str(scenario_file(tmp / 's.yaml', 400.0))], tmp)
    try:
        rc, out, s = lp.finish(300.0)
    finally:
        lp.kill()
    took = time.monotonic() - lp.t0
    g = (s or {}).get('graph', {})
    stop_s = g.get('stop_s')
    return {'outcome': f'{g.get("end_kind")} at sim {(s or {}).get("sim_time_s")} s; run wall '
                       f'time {(s or {}).get("wall_time_s", float("nan")):.1f} s (limit '
                       f'{timeout_s:g} s), graph stop '
                       f'{stop_s if stop_s is None else round(stop_s, 1)} s; the launcher '
                       f'process exited {took:.1f} s after it was started',
            'exit_code': rc, 'lost': None, 'message': _graph_message(s, out)}


def fault_run_length(tmp: Path, what: str, runner: str) -> Row:
    """``duration_s: 1e9`` (unreachable goal) or ``dt_s: 1e-9``: exit 2, one line, at once."""
    scen = scenario_file(tmp / 's.yaml', 1e9 if what == 'duration' else 30.0)
    args = ['--scenario', str(scen)] + (['--set', 'simulator.dt_s=1e-9'] if what == 'dt' else [])
    module = 'rover_bringup.launcher' if runner == 'launcher' else 'rover_bringup.headless'
    r = run_cli(['-m', module, '--quiet', *args] if runner == 'launcher'
                else ['-m', module, *args], timeout_s=120.0)
    return _cli_row(runner, r)


_DISK_MIB = 2


class SmallDisk:
    """A ``_DISK_MIB`` MiB tmpfs mounted at ``path`` (we run as root), or None if mount fails."""

    def __init__(self, path: Path) -> None:
        self.path = path
        path.mkdir(parents=True, exist_ok=True)
        r = subprocess.run(['mount', '-t', 'tmpfs', '-o', f'size={_DISK_MIB}m', 'tmpfs',
                            str(path)], capture_output=True, text=True)
        self.mounted = r.returncode == 0
        self.why = r.stderr.strip()

    def fill(self) -> None:
        """Fill the disk to the last byte (unbuffered writes until ENOSPC)."""
        with open(self.path / 'filler', 'wb', buffering=0) as f:
            for size in (65536, 1):
                try:
                    while True:
                        f.write(b'\0' * size)
                except OSError:
                    pass

    def close(self) -> None:
        """Unmount it."""
        if self.mounted:
            subprocess.run(['umount', str(self.path)], capture_output=True)


def _fsize_limit(limit: int) -> Callable[[], None]:
    def apply() -> None:
        import resource
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)  # a write past the limit fails: EFBIG
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return apply


def fault_disk_full_recording(tmp: Path, layout: str) -> Row:
    """Record to a 2 MiB tmpfs (``layout`` mcap: one file, dir: a bag directory) until full."""
    disk = SmallDisk(tmp / 'disk')
    try:
        base = disk.path if disk.mounted else tmp
        bag = base / ('run.mcap' if layout == 'mcap' else 'run_bag')
        lp_args = ['--quiet', '--record', str(bag), '--scenario',
                   str(scenario_file(tmp / 's.yaml', 200.0))]
        r = run_cli(['-m', 'rover_bringup.launcher', '--json', str(tmp / 'summary.json'),
                     *lp_args], timeout_s=1200.0,
                    preexec_fn=None if disk.mounted else _fsize_limit(_DISK_MIB * 2**20))
        s = json.loads((tmp / 'summary.json').read_text()) if (tmp / 'summary.json').exists() \
            else None
        rec = (s or {}).get('recording', {})
        n, why = recovered_count(bag) if bag.exists() else (0, 'no bag')
        how = (f'{_DISK_MIB} MiB tmpfs' if disk.mounted
               else f'RLIMIT_FSIZE {_DISK_MIB} MiB (mount failed: {disk.why})')
        errors = sum(1 for x in (r['out'] + r['err']).splitlines() if 'error' in x.lower())
        return {'outcome': f"{how}: {(s or {}).get('graph', {}).get('end_kind')}; "
                           f"{errors} error line(s); summary recorded "
                           f"{rec.get('total_recorded')}, lost to the write error "
                           f"{rec.get('lost_to_write_error')}; --recover reads {n}"
                           + (' (= recorded)' if n == rec.get('total_recorded')
                              else ' (DIFFERS)'),
                'exit_code': r['rc'], 'lost': lost(s), 'stderr_tail': r['err'][-3000:],
                'message': next((x for x in r['err'].splitlines() if 'recording failed' in x),
                                r['last'])}
    finally:
        disk.close()


def fault_disk_full_at_start(tmp: Path, how: str) -> Row:
    """Start a recording that cannot start: a full disk, or a path that cannot be created."""
    disk = SmallDisk(tmp / 'disk') if how == 'full' else None
    try:
        if disk is not None and disk.mounted:
            disk.fill()
            bag = disk.path / 'run.mcap'
            what = f'{_DISK_MIB} MiB tmpfs, full'
        elif how == 'full':  # no mount: /dev/full fails every write with ENOSPC
            bag = Path('/dev/full')
            what = '/dev/full (mount failed)'
        else:
            (tmp / 'file').write_text('x')
            bag = tmp / 'file' / 'run.mcap'  # a path under a regular file: ENOTDIR
            what = 'a path under a regular file'
        r = run_cli(['-m', 'rover_bringup.launcher', '--quiet', '--record', str(bag),
                     '--scenario', str(scenario_file(tmp / 's.yaml', 30.0))], timeout_s=300.0)
        left = [p.name for p in bag.parent.glob('run*')] if bag.parent.is_dir() else []
        return _cli_row(f"{what}; files left: {left or 'none'}", r)
    finally:
        if disk is not None:
            disk.close()


def _zstd_bomb(expand_gib: int) -> bytes:
    """Concatenated zstd frames of 64 MiB of zeros: ~2 KiB each, ``expand_gib`` GiB in all."""
    import zstandard
    frame = zstandard.ZstdCompressor(level=19).compress(bytes(64 * 2**20))
    return frame * (16 * expand_gib)


def fault_bag_bomb(tmp: Path, kind: str) -> Row:
    """Put a crafted hostile MCAP through ``bag --verify``, ``--recover --verify``, ``bag play``.

    ``zstd``: a zstd chunk that expands to 4 GiB and says so; ``zstd-liar``: the same chunk
    declaring 1 000 bytes; ``crc0``: a CRC-0 chunk of garbage declaring 4 GiB (the issue's
    8.8 KB bomb); ``crc0-64m``: one declaring 64 MiB, under the cap.
    """
    from support.hostile import chunk, crafted_bag
    gib = 4 * 2**30
    if kind == 'zstd':
        c = chunk(_zstd_bomb(4), compression='zstd', declared=gib)
    elif kind == 'zstd-liar':
        c = chunk(_zstd_bomb(4), compression='zstd', declared=1000)
    elif kind == 'crc0':
        c = chunk(os.urandom(8800), compression='', declared=gib, crc=0)
    else:
        import zstandard
        c = chunk(zstandard.compress(bytes(64 * 2**20)), compression='zstd',
                  declared=64 * 2**20, crc=0)
    bag = crafted_bag(tmp / 'bomb.mcap', c)
    size = bag.stat().st_size
    runs = {'--verify': run_cli(['-m', 'rover_bag', str(bag), '--verify'], timeout_s=600),
            '--recover --verify': run_cli(['-m', 'rover_bag', str(bag), '--recover', '--verify'],
                                          timeout_s=600),
            'play': run_cli(['-m', 'rover_bag', 'play', str(bag)], timeout_s=600)}
    parts = [f"{k}: exit {r['rc']}, {r['rss_mib']:.0f} MiB, {r['wall_s']:.1f} s"
             + (' TRACEBACK' if 'Traceback' in r['err'] else '') for k, r in runs.items()]
    worst = max(runs.values(), key=lambda r: r['rss_mib'])
    return {'outcome': f'{size / 1024:.1f} KiB file; ' + '; '.join(parts)
                       + f"; peak RSS {worst['rss_mib']:.0f} MiB",
            'exit_code': runs['--verify']['rc'], 'lost': None,
            'message': runs['--verify']['last']}


def fault_yaml_laughs(tmp: Path, where: str) -> Row:
    """Give ``where`` a "billion laughs" YAML file (10**9 items by aliases)."""
    from support.hostile import bag_dir, laughs
    if where == 'metadata.yaml':
        bag = bag_dir(tmp / 'b')
        (bag / 'metadata.yaml').write_text('rosbag2_bagfile_information:\n  x: 1\n' + laughs())
        r = run_cli(['-m', 'rover_bag', 'info', str(bag)])
    elif where == 'scenario':
        p = tmp / 'laughs.yaml'
        p.write_text('scenario:\n' + laughs('landmarks', '  '))
        r = run_cli(['-m', 'rover_bringup.launcher', '--quiet', '--scenario', str(p)])
    elif where == 'params':
        p = tmp / 'params.yaml'
        p.write_text('simulator:\n  ros__parameters:\n' + laughs('landmarks', '    '))
        r = run_cli(['-m', 'rover_bringup.launcher', '--quiet', '--params', str(p)])
    else:  # duplicate keys: not last-wins
        p = tmp / 'dup.yaml'
        p.write_text((CONFIG / 'scenario_paper.yaml').read_text().replace(
            'scenario:\n', 'scenario:\n  duration_s: 10.0\n', 1) + '  duration_s: 20.0\n')
        r = run_cli(['-m', 'rover_bringup.launcher', '--quiet', '--scenario', str(p)])
    return _cli_row(f"{len(r['last'])}-char message", r)


def fault_metadata_outside(tmp: Path, entry: str) -> Row:
    """Read a bag directory whose ``metadata.yaml`` names ``entry`` (outside it) as its file."""
    from support.hostile import bag_dir, set_files
    bag = bag_dir(tmp / 'b')
    set_files(bag, [entry])
    r = run_cli(['-m', 'rover_bag', 'info', str(bag)])
    return _cli_row('bag info', r)


def fault_dense_world(tmp: Path, n: int = 2000, processes: str = 'many') -> Row:
    """``n`` landmarks all in view (over ``max_detections_per_scan``): graph = headless."""
    from support.processes import dense_scenario
    scen = dense_scenario(tmp / 'dense.yaml', n, 1.8)
    h = run_cli(['-m', 'rover_bringup.headless', '--scenario', str(scen), '--trajectory',
                 str(tmp / 'headless.csv')], timeout_s=600)
    lp = LaunchProcess(['--quiet', '--processes', processes, '--scenario', str(scen),
                        '--trajectory', str(tmp / 'graph.csv')], tmp)
    try:
        rc, out, s = lp.finish(600.0)
    finally:
        lp.kill()
    a, b = tmp / 'headless.csv', tmp / 'graph.csv'
    same = a.exists() and b.exists() and a.read_bytes() == b.read_bytes()
    trunc = [st for st in _node_stats(s) if 'truncated_scans' in st]
    return {'outcome': f"{n} landmarks in view, {processes} processes: graph "
                       f"{(s or {}).get('graph', {}).get('end_kind')} ({(s or {}).get('steps')} "
                       f"steps), headless exit {h['rc']}; trajectories bit-identical: "
                       f"{'yes' if same else 'NO'}"
                       + (f"; scans truncated {trunc[0].get('truncated_scans')}" if trunc else ''),
            'exit_code': rc, 'lost': None, 'message': _graph_message(s, out)}


def _foxglove_run(tmp: Path, record: bool = True) -> tuple[LaunchProcess, int | None]:
    """Start a long lockstep run with ``--foxglove 0``; (the launcher, the bridge's port)."""
    import re
    args = ['--foxglove', '0', '--scenario', str(scenario_file(tmp / 's.yaml', 400.0))]
    if record:
        args += ['--record', str(tmp / 'run.mcap')]
    lp = LaunchProcess(args, tmp)
    if not lp.wait_progress(120.0):
        return lp, None
    for line in lp.lines:
        m = re.search(r'ws://127\.0\.0\.1:(\d+)', line)
        if m:
            return lp, int(m.group(1))
    return lp, None


def fault_foxglove_stuck(tmp: Path) -> Row:
    """Connect a Foxglove client to every topic that stops reading; then SIGINT the run."""
    from support.foxglove_clients import subscribed_client
    lp, port = _foxglove_run(tmp)
    try:
        if port is None:
            return {'outcome': 'never started', 'exit_code': None, 'lost': None}
        import socket
        sock = socket.socket()
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_RCVBUF, 4096)  # fills at once
        sock.connect(('127.0.0.1', port))
        ws = subscribed_client(port, topics=None, max_queue=1, sock=sock)  # one frame, no more
        time.sleep(10.0)  # the fault: the client stays connected, not reading, while sent to
        t0 = time.monotonic()
        os.kill(lp.proc.pid, signal.SIGINT)
        rc, out, s = lp.finish(120.0)
        took = time.monotonic() - t0
        ws.socket.close()
    finally:
        lp.kill()
    bag = tmp / 'run.mcap'
    v = run_cli(['-m', 'rover_bag', str(bag), '--verify'])
    blocked = 'Foxglove server stop still blocked' in out
    stop_s = (s or {}).get('graph', {}).get('stop_s')
    stop_text = '?' if stop_s is None else f'{stop_s:.2f}'
    server = 'timed out, left to a daemon thread' if blocked else 'returned in time'
    return {'outcome': f"{(s or {}).get('graph', {}).get('end_kind')}; exited {took:.2f} s "
                       f"after SIGINT, graph stop (bag closed) {stop_text} s; server stop "
                       f"{server}; bag --verify exit {v['rc']}",
            'exit_code': rc, 'lost': lost(s), 'message': _graph_message(s, out),
            'took_s': took}


def fault_foxglove_resets(tmp: Path, n: int = 300) -> Row:
    """``n`` Foxglove client sessions that subscribe to everything and reset (RST)."""
    from support.foxglove_clients import reset, subscribed_client
    lp, port = _foxglove_run(tmp, record=False)
    done = 0
    try:
        if port is None:
            return {'outcome': 'never started', 'exit_code': None, 'lost': None}
        for _ in range(n):
            if lp.proc.poll() is not None:
                break
            ws = subscribed_client(port, topics=None)
            ws.recv()  # a message frame: the server is sending to this client
            reset(ws)
            done += 1
        os.kill(lp.proc.pid, signal.SIGINT)
        rc, out, s = lp.finish(120.0)
    finally:
        lp.kill()
    noise = sum(1 for x in out.splitlines()
                if 'Broken pipe' in x or 'Connection reset' in x or 'os error' in x)
    return {'outcome': f"{done} sessions reset; {noise} 'Broken pipe'/'Connection reset' log "
                       f"lines; run {(s or {}).get('graph', {}).get('end_kind')} (SIGINTed after)",
            'exit_code': rc, 'lost': None, 'message': _graph_message(s, out)}


def fault_foxglove_stuck_bridge(tmp: Path) -> Row:
    """Close the bridge alone while it floods 200 kB strings to a client that stopped reading."""
    from support.foxglove_clients import flooding_bridge, subscribed_client
    with flooding_bridge() as (bridge, stop):
        ws = subscribed_client(bridge.port, max_queue=1)
        deadline = time.monotonic() + 60.0
        while bridge.relayed.get('/big', 0) < 2000 and time.monotonic() < deadline:
            time.sleep(0.05)
        stop.set()
        t0 = time.monotonic()
        bridge.close()
        took = time.monotonic() - t0
        timed_out = bridge.stop_timed_out
        ws.socket.close()
    return {'outcome': f"{bridge.relayed.get('/big', 0)} frames queued to the stuck client; "
                       f"close() returned in {took:.2f} s (stop_timed_out {timed_out})",
            'exit_code': None, 'lost': None, 'message': '', 'took_s': took}


FAULTS: dict[str, Callable[[Path], Row]] = {
    'clean run (many processes, 30 s)': lambda t: fault_clean_run(t),
    'clean run next to 2 CPU hogs (many processes, 30 s)': fault_clean_run_loaded,
    'SIGKILL simulator': lambda t: fault_kill_node(t, 'simulator'),
    'SIGKILL ekf_slam': lambda t: fault_kill_node(t, 'ekf_slam'),
    'SIGKILL di_controller': lambda t: fault_kill_node(t, 'di_controller'),
    'SIGSTOP ekf_slam (stalled node)': lambda t: fault_stop_node(t, 'ekf_slam'),
    'SIGKILL launcher': fault_kill_launcher,
    'SIGINT launcher': lambda t: fault_signal_launcher(t, signal.SIGINT),
    'SIGTERM launcher': lambda t: fault_signal_launcher(t, signal.SIGTERM),
    'SIGSTOP ekf_slam in real time (watchdog)': fault_realtime_watchdog,
    **{f'SIGSTOP {node} {pause_s} s in real time, then SIGCONT':
       (lambda t, node=node, pause_s=pause_s: fault_pause_realtime(t, node, pause_s))
       for node in ('ekf_slam', 'simulator') for pause_s in (0.2, 0.5, 1.0, 2.0)},
    f'future-stamped 10000-point PoseArray on {graph.default_name("landmark_detections")}':
        fault_future_detections,
    'landmarks invisible 20-60 s (scenario landmark_dropouts)': fault_landmark_dropout,
    'scenario without goal': lambda t: fault_config(t, 'no goal'),
    'scenario YAML syntax error': lambda t: fault_config(t, 'YAML syntax error'),
    'undecodable scenario file': lambda t: fault_config(t, 'undecodable file'),
    'paper bag with 20 flipped bytes': fault_damaged_bag,
    # issue 15
    'two lockstep runs at once, one process each, no domain set':
        lambda t: fault_two_runs(t, 'one'),
    'two lockstep runs at once, --processes many, no domain set':
        lambda t: fault_two_runs(t, 'many'),
    'two lockstep runs forced onto one domain (--domain N), one process each':
        lambda t: fault_two_runs(t, 'one', same_domain=True),
    'two lockstep runs forced onto one domain (--domain N), --processes many':
        lambda t: fault_two_runs(t, 'many', same_domain=True),
    'intruder publishing /control/thrust at 200 Hz, lockstep':
        lambda t: fault_intruder(t, 'thrust'),
    'intruder publishing /control/thrust at 200 Hz, real time':
        lambda t: fault_intruder(t, 'thrust', 'realtime'),
    'intruder publishing /control/thrust at 200 Hz, real time, foreign_publishers: refuse':
        lambda t: fault_intruder(t, 'thrust', 'realtime', refuse=True),
    'stale /clock publisher (t = 0 at 200 Hz), lockstep': lambda t: fault_intruder(t, 'clock'),
    **{f'--wall-timeout 3, {name}': (lambda t, extra=extra: fault_wall_timeout(t, extra))
       for name, extra in (('one process, EventsExecutor (lockstep)', ()),
                           ('one process, --executor single', ('--executor', 'single')),
                           ('one process, real time', ('--clock', 'realtime')),
                           ('--processes many', ('--processes', 'many')))},
    **{f'{what} ({runner})': (lambda t, k=k, runner=runner: fault_run_length(t, k, runner))
       for k, what in (('duration', 'duration_s: 1e9'), ('dt', 'dt_s: 1e-9 (--set)'))
       for runner in ('launcher', 'headless')},
    'disk full during recording, one .mcap': lambda t: fault_disk_full_recording(t, 'mcap'),
    'disk full during recording, bag directory': lambda t: fault_disk_full_recording(t, 'dir'),
    'disk full before the start': lambda t: fault_disk_full_at_start(t, 'full'),
    'unwritable recording path': lambda t: fault_disk_full_at_start(t, 'unwritable'),
    'zstd bomb MCAP (131 KB, expands to 4 GiB, declares it)': lambda t: fault_bag_bomb(t, 'zstd'),
    'zstd bomb MCAP (131 KB, expands to 4 GiB, declares 1000 B)':
        lambda t: fault_bag_bomb(t, 'zstd-liar'),
    'CRC-0 bomb MCAP (8.8 KB of garbage declaring 4 GiB)': lambda t: fault_bag_bomb(t, 'crc0'),
    'CRC-0 bomb MCAP (zeros declaring 64 MiB, under the cap)':
        lambda t: fault_bag_bomb(t, 'crc0-64m'),
    **{f'YAML billion laughs in {where}': (lambda t, where=where: fault_yaml_laughs(t, where))
       for where in ('metadata.yaml', 'scenario', 'params')},
    'YAML duplicate key in a scenario': lambda t: fault_yaml_laughs(t, 'duplicate'),
    'metadata.yaml naming /etc/passwd': lambda t: fault_metadata_outside(t, '/etc/passwd'),
    'metadata.yaml naming ../x': lambda t: fault_metadata_outside(t, '../x'),
    '2 000 landmarks in view (> max_detections_per_scan 64), --processes many':
        fault_dense_world,
    'stuck Foxglove client (bridge alone, 200 kB frames), close()': fault_foxglove_stuck_bridge,
    'stuck Foxglove client subscribed to every topic, launcher SIGINTed': fault_foxglove_stuck,
    '300 Foxglove client sessions with abrupt resets (RST)': fault_foxglove_resets,
}


# Which test of `make test` covers each row (first matching substring of the fault's name).
COVERED_BY: tuple[tuple[str, str], ...] = (
    ('clean run (many', 'test_launcher_options.py::test_multi_process_recording_loses_nothing'),
    ('SIGKILL ekf_slam', 'test_faults_supervision.py::'
                         'test_a_killed_node_ends_the_run_named_and_the_bag_keeps_every_topic'),
    ('SIGSTOP ekf_slam (stalled', 'test_faults_supervision.py::'
                                  'test_a_stalled_node_ends_the_run_within_the_stall_timeout '
                                  '(di_controller)'),
    ('SIGKILL launcher', 'test_faults_supervision.py::'
                         'test_children_die_with_a_sigkilled_launcher'),
    ('SIGINT launcher', 'test_graph.py::test_launcher_cli_stops_on_sigint'),
    ('SIGSTOP ekf_slam in real time (watchdog)', 'test_faults_watchdog.py::'
     'test_stale_inputs_command_zero_thrust_once_per_step_then_resume'),
    ('SIGSTOP ekf_slam 2.0 s', 'test_faults_pauses.py::'
                               'test_a_paused_node_in_real_time_does_not_end_the_run[ekf_slam-2.0]'),
    ('SIGSTOP simulator 2.0 s', 'test_faults_pauses.py::'
     'test_a_paused_node_in_real_time_does_not_end_the_run[simulator-2.0]'),
    ('future-stamped', 'test_faults_inputs.py::'
                       'test_a_fake_input_ends_a_lockstep_run_naming_its_publisher'),
    ('landmarks invisible', 'test_faults_dropouts.py::'
                            'test_landmark_dropout_slam_coasts_and_the_run_goes_on'),
    ('scenario without goal', 'test_faults_config.py::'
                              'test_a_scenario_without_a_required_key_fails'),
    ('scenario YAML syntax', 'test_faults_config.py::'
                             'test_yaml_errors_are_one_line_with_file_line_and_column'),
    ('undecodable', 'test_faults_config.py::test_undecodable_files_are_named'),
    ('flipped bytes', 'test_bag_format.py::test_corrupt_chunk_raises_bag_error_while_reading'),
    ('at once, one process each, no domain', 'test_two_runs.py::'
     'test_two_lockstep_runs_at_once_get_two_domains_and_equal_results'),
    ('forced onto one domain', 'test_intruders.py::test_foreign_publishers_of_the_thrust '
                               '(the same node name twice; unit)'),
    ('thrust at 200 Hz, lockstep', 'test_faults_inputs.py::'
     'test_a_fake_input_ends_a_lockstep_run_naming_its_publisher; test_intruders.py::'
     'test_a_lockstep_simulator_ends_the_run_naming_the_intruder'),
    ('refuse', 'test_trust_runs.py::test_a_realtime_run_refusing_an_intruder_ends_as_foreign; '
               'test_intruders.py::'
               'test_a_node_names_counts_and_optionally_refuses_a_second_publisher[refuse] '
               '(one node)'),
    ('thrust at 200 Hz, real time', 'test_trust_runs.py::'
     'test_a_realtime_run_reports_an_intruder_and_goes_on'),
    ('EventsExecutor', 'test_faults_pauses.py::'
                       'test_the_wall_timeout_ends_a_run_in_every_executor_and_mode[one-events]'),
    ('--executor single', 'test_faults_pauses.py::'
                          'test_the_wall_timeout_ends_a_run_in_every_executor_and_mode[one-single]'),
    ('--wall-timeout 3, one process, real time', 'test_faults_pauses.py::'
     'test_the_wall_timeout_ends_a_run_in_every_executor_and_mode[one-realtime]'),
    ('--wall-timeout 3, --processes many', 'test_faults_pauses.py::'
     'test_the_wall_timeout_ends_a_run_in_every_executor_and_mode[many]'),
    ('(headless)', 'test_limits.py::test_headless_refuses_out_of_bounds_runs_in_one_line'),
    ('(launcher)', 'test_limits.py::test_run_length_bounds (the check both runners use)'),
    ('during recording, one .mcap', 'test_trust_runs.py::'
     'test_a_full_disk_during_recording_ends_the_run_with_its_own_code (RLIMIT_FSIZE)'),
    ('during recording, bag directory', 'test_bag_write_errors.py::'
                                        'test_full_disk_in_a_bag_directory (writer)'),
    ('disk full before the start', 'test_bag_write_errors.py::'
     'test_recorder_that_cannot_start_raises_one_line_and_leaves_nothing'),
    ('unwritable', 'test_bag_cli.py::test_record_that_cannot_create_its_bag_exits_2_in_one_line'),
    ('declares it)', 'test_bag_hostile.py::test_cli_on_a_bomb_is_one_line'),
    ('declares 1000 B', 'test_bag_hostile.py::'
                        'test_zstd_bomb_that_lies_about_its_size_stops_at_the_declared_size'),
    ('declaring 4 GiB', 'test_bag_hostile.py::test_crc0_chunk_claiming_4_gib_is_refused_at_once'),
    ('declaring 64 MiB', 'test_bag_hostile.py::'
                         'test_crc0_garbage_chunk_under_the_cap_costs_one_step_not_its_claim'),
    ('laughs in metadata.yaml', 'test_bag_hostile.py::'
                                'test_metadata_yaml_billion_laughs_duplicates_and_size'),
    ('laughs in scenario', 'test_strict_yaml.py::'
                           'test_scenario_billion_laughs_is_refused_in_bounded_memory'),
    ('laughs in params', 'test_strict_yaml.py::test_params_billion_laughs_is_refused'),
    ('duplicate key', 'test_strict_yaml.py::'
                      'test_duplicate_keys_are_refused_in_scenario_params_and_profiles'),
    ('metadata.yaml naming', 'test_bag_hostile.py::'
                             'test_metadata_may_only_name_files_inside_the_bag'),
    ('landmarks in view', 'test_dense_world.py::test_300_landmarks_in_view_graph_equals_headless'),
    ('bridge alone', 'test_foxglove_faults.py::'
                     'test_a_client_that_stops_reading_does_not_hold_the_close'),
    ('abrupt resets', 'test_foxglove_faults.py::test_clients_that_reset_are_counted_not_logged'),
)


def covered_by(fault: str) -> str:
    """Return the test of `make test` that covers ``fault``, or 'bench only'."""
    return next((t for key, t in COVERED_BY if key in fault), 'bench only')


def _cell(value: Any) -> str:
    return '-' if value is None or value == '' else str(value).replace('|', '\\|')


def print_tables(rows: list[Row], doc: bool = False) -> None:
    """Print the rows as a Markdown table (``doc``: the docs/trust.md columns)."""
    if doc:
        print('| fault | outcome | exit code | messages lost | covered by (`make test`) |')
        print('|---|---|---|---|---|')
    else:
        print('| fault | outcome | exit code | messages lost | message | time [s] | covered by |')
        print('|---|---|---|---|---|---|---|')
    for r in rows:
        cells = [r['fault'], r['outcome'], r.get('exit_code'), r.get('lost')]
        if not doc:
            cells += [r.get('message'), f"{r['wall_s']:.0f}"]
        test = covered_by(r['fault'])
        cells.append(test if test == 'bench only' else f'`{test}`')
        print('| ' + ' | '.join(_cell(c) for c in cells) + ' |')


def main(argv: Sequence[str] | None = None) -> int:
    """Run the fault matrix (command line); print the table."""
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--only', nargs='+', default=[], help='substrings of fault names to run')
    ap.add_argument('--json', help='write the rows as JSON here')
    ap.add_argument('--from-json', nargs='+', default=[], metavar='FILE',
                    help="print the table of earlier runs' --json files (a later file's row "
                         'replaces an earlier one of the same fault); run nothing')
    ap.add_argument('--doc', action='store_true',
                    help='print the docs/trust.md table (fault, outcome, exit code, lost, test)')
    args = ap.parse_args(argv)
    if args.from_json:
        by_name: dict[str, Row] = {}
        for f in args.from_json:
            by_name.update({r['fault']: r for r in json.loads(Path(f).read_text())})
        print_tables([by_name[n] for n in FAULTS if n in by_name], doc=args.doc)
        return 0
    rows = []
    for name, fn in FAULTS.items():
        if args.only and not any(o.lower() in name.lower() for o in args.only):
            continue
        with tempfile.TemporaryDirectory(prefix='rover_fault_') as tmp:
            t0 = time.monotonic()
            try:
                row = fn(Path(tmp))
            except Exception as exc:  # noqa: BLE001 - a broken fault is a row too
                row = {'outcome': f'bench error: {type(exc).__name__}: {exc}',
                       'exit_code': None, 'lost': None}
            row['fault'], row['wall_s'] = name, time.monotonic() - t0
            if 'message' not in row:  # the issue-9 rows: how the run ended
                row['message'] = (_graph_message(row['summary']) if row.get('summary')
                                  else row['outcome'] if 'stderr_lines' in row else '')
            for key in ('outcome', 'message'):  # the temporary directory's name is noise
                if isinstance(row.get(key), str):
                    row[key] = row[key].replace(tmp + '/', '')
        rows.append(row)
        print(f"[faults] {name}: {row['outcome']} (exit {row.get('exit_code')}, "
              f"lost {row.get('lost')}, {row['wall_s']:.0f} s)\n[faults]   message: "
              f"{row.get('message') or '-'}", file=sys.stderr, flush=True)
    print_tables(rows, doc=args.doc)
    if args.json:
        slim = [{k: v for k, v in r.items() if k != 'summary'} for r in rows]
        Path(args.json).write_text(json.dumps(slim, indent=2, default=str) + '\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
