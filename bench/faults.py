"""Fault matrix: run every fault of issue 9 against the launcher and print what happened.

    python bench/faults.py [--only NAME ...] [--markdown]

Each row: the fault, the outcome, the launcher's exit code, and the messages lost (published
minus recorded, summed over the graph topics, from the launcher's JSON; for a SIGKILLed
launcher, what `--recover` reads back). Runs one fault at a time (2-core machine); the whole
matrix takes a few minutes. The real-time pauses (ekf_slam or the simulator SIGSTOPped 0.2,
0.5, 1 or 2 s, then SIGCONTed) report the steps the monitor gave up, its longest wait for a
step, the late commands and the simulator's overruns; test_faults_pauses.py runs the 2 s
ones. The launcher-process helpers (LaunchProcess, node_pids, alive) are
test/support/processes.py's, shared with test/test_faults_*.py.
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
    bag = tmp / 'run.mcap'
    witness_bag = tmp / 'witness.mcap'
    witness = subprocess.Popen([sys.executable, '-m', 'rover_bringup.recorder_node',
                                '-o', str(witness_bag), '--all', '--discovery-period', '0.05',
                                '--ros-args', '-r', '__node:=witness_recorder'],
                               cwd=str(ROOT),
                               stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    lp = LaunchProcess(['--processes', 'many', '--record', str(bag),
                        '--wait-for', 'witness_recorder',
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


def _inject_future_detections(stop: threading.Event, sent: list[int]) -> None:
    """Own context: at clock step 100 publish a 10000-point PoseArray stamped at step 105."""
    import rclpy
    from geometry_msgs.msg import Pose, PoseArray
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock
    from rover_common import codec
    from rover_common.ros import CLOCK_QOS, STEP_QOS, ReadyAnnouncer, all_matched, writers_matched
    ctx = Context()
    rclpy.init(context=ctx)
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
    stop, sent = threading.Event(), []
    th = threading.Thread(target=_inject_future_detections, args=(stop, sent), daemon=True)
    th.start()
    time.sleep(1.0)
    lp = LaunchProcess(['--quiet', '--record', str(tmp / 'run.mcap'), '--scenario', scen,
                        '--trajectory', str(tmp / 'faked.csv'), '--wait-for', 'fault_injector'],
                       tmp)
    rc, out, s = lp.finish(300.0)
    stop.set()
    th.join(timeout=10)
    same = (tmp / 'ref.csv').read_bytes() == (tmp / 'faked.csv').read_bytes()
    rec = s['recording']['topics'][DETECTIONS] if s else {}
    return {'outcome': f"{'sent' if sent else 'NOT sent'}; dropped by ekf_slam (the bag has "
                       f"{rec.get('recorded')} = {rec.get('published')} steps + the fake); "
                       f"trajectory "
                       f"bit-identical to the clean run: "
                       f"{'yes' if same else 'NO'}",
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


def wait_sim_time(t_s: float, timeout_s: float = 60.0) -> bool:
    """Wait until the graph's /clock reaches ``t_s``; False after ``timeout_s`` of wall time."""
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from rosgraph_msgs.msg import Clock
    from rover_common.ros import CLOCK_SUB_QOS
    ctx = Context()
    rclpy.init(context=ctx)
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
    lp = LaunchProcess(['--processes', 'many', '--clock', 'realtime',
                        '--scenario', str(scenario_file(tmp / 's.yaml', duration_s))], tmp)
    try:
        if not lp.wait_progress(120.0) or not wait_sim_time(2.0):
            return None, ''.join(lp.lines), None
        pause_node(lp, node, pause_s)
        return lp.finish(duration_s + 120.0)
    finally:
        lp.kill()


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
}


def main(argv: Sequence[str] | None = None) -> int:
    """Run the fault matrix (command line); print the table."""
    ap = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    ap.add_argument('--only', nargs='+', default=[], help='substrings of fault names to run')
    ap.add_argument('--json', help='write the rows as JSON here')
    args = ap.parse_args(argv)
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
        rows.append(row)
        print(f"[faults] {name}: {row['outcome']} (exit {row.get('exit_code')}, "
              f"lost {row.get('lost')}, "
              f"{row['wall_s']:.0f} s)", file=sys.stderr, flush=True)
    print('| fault | outcome | exit code | messages lost |')
    print('|---|---|---|---|')
    for r in rows:
        lost_s = '-' if r.get('lost') is None else str(r['lost'])
        code = '-' if r.get('exit_code') is None else str(r['exit_code'])
        print(f"| {r['fault']} | {r['outcome']} | {code} | {lost_s} |")
    if args.json:
        slim = [{k: v for k, v in r.items() if k != 'summary'} for r in rows]
        Path(args.json).write_text(json.dumps(slim, indent=2, default=str) + '\n')
    return 0


if __name__ == '__main__':
    sys.exit(main())
