"""Viewers never hold a run hostage: a stuck Foxglove client, clients that reset, signals.

A client that subscribes and then stops reading blocks foxglove-sdk's server stop for tens
of seconds; ``FoxgloveBridge.close`` returns anyway (the stop goes on on a daemon thread,
``stop_timed_out``). Clients that reset their connection are counted (``client_errors``),
not logged. How long the close takes is measured in ``bench/faults.py``, not here.

The launcher's stop (``GraphRun.stop``) closes the bag before it stops the bridge (an event
log, not timing), and a signal during a stop that would never end cuts it short: the second
SIGINT ends the process with 130, a third one exits at once even if the phase ignores it.
"""
from __future__ import annotations

import signal
import subprocess
import sys
import textwrap
import threading
import time
from pathlib import Path
from typing import Any, Iterator

import pytest

pytest.importorskip('foxglove')
pytest.importorskip('websockets.sync.client')

from rover_bag.recover import MAGIC  # noqa: E402
from rover_bag.writer import BagWriter  # noqa: E402
from rover_bringup.config import default_config_path  # noqa: E402
from rover_bringup.foxglove_bridge import FoxgloveBridge  # noqa: E402
from rover_bringup.run.graph_run import GraphRun, LaunchConfig  # noqa: E402
from support.foxglove_clients import flooding_bridge, reset, subscribed_client  # noqa: E402

WAIT_S = 60.0  # bound on each condition wait (a hang detector, not a timing claim)


def _wait(cond: Any, what: str) -> None:
    end = time.monotonic() + WAIT_S
    while not cond():
        assert time.monotonic() < end, f'not within {WAIT_S} s: {what}'
        time.sleep(0.01)


@pytest.fixture
def graph() -> Iterator[tuple[Any, threading.Event]]:
    """Yield a bridge on a node whose publisher floods /big (200 kB strings) from a thread."""
    with flooding_bridge() as got:
        yield got


def test_a_client_that_stops_reading_does_not_hold_the_close(graph: Any) -> None:
    bridge, stop = graph
    subscribed_client(bridge.port, max_queue=1)  # reads one frame into its queue, then no more
    _wait(lambda: bridge.relayed.get('/big', 0) >= 2000, 'the stuck client is sent 2000 frames')
    stop.set()
    closer = threading.Thread(target=bridge.close)
    closer.start()
    closer.join(WAIT_S)
    assert not closer.is_alive(), 'close() blocked on the stuck client'
    assert bridge.stop_timed_out and bridge.stats()['stop_timed_out']


def test_clients_that_reset_are_counted_not_logged(graph: Any,
                                                   capfd: pytest.CaptureFixture[str]) -> None:
    bridge, _stop = graph
    before = bridge.stats()['client_errors']
    for _ in range(20):
        ws = subscribed_client(bridge.port)
        ws.recv()  # a message frame: the server is sending to this client
        reset(ws)  # an abrupt reset (RST), as a killed viewer
    _wait(lambda: bridge.stats()['client_errors'] - before >= 20, '20 resets counted')
    err = capfd.readouterr().err
    assert 'Connection reset' not in err and 'Broken pipe' not in err, err


def _finalised(path: Path) -> bool:
    """Whether the MCAP file ends with its closing magic (footer written, file complete)."""
    data = path.read_bytes()
    return len(data) > 2 * len(MAGIC) and data.endswith(MAGIC)


class _Bag:
    """The run's recorder, reduced to its bag: close() finalises it and logs the event."""

    def __init__(self, path: Path, events: list[Any]) -> None:
        self.path, self.events = path, events
        self.writer = BagWriter(path)

    def close(self) -> None:
        self.writer.close()
        self.events.append('bag closed')


class _BridgeView:
    """The live view around a real bridge: logs whether the bag is final when its stop begins."""

    def __init__(self, bridge: FoxgloveBridge, bag: Path, events: list[Any]) -> None:
        self.bridge, self.bag, self.events = bridge, bag, events

    def close(self) -> None:
        self.events.append(('bridge stop begins', _finalised(self.bag)))
        self.bridge.close()
        self.events.append('bridge stopped')


def _bare_run() -> GraphRun:
    """Return a launcher run with nothing started: its stop() runs only what is attached."""
    return GraphRun(LaunchConfig(params=str(default_config_path('params.yaml')),
                                 scenario=str(default_config_path('scenario_paper.yaml')),
                                 quiet=True))


def test_the_stop_closes_the_bag_before_the_bridge_with_a_stuck_client(graph: Any,
                                                                        tmp_path: Path) -> None:
    bridge, stop = graph
    subscribed_client(bridge.port, max_queue=1)  # reads one frame, then no more
    _wait(lambda: bridge.relayed.get('/big', 0) >= 2000, 'the stuck client is sent 2000 frames')
    stop.set()
    events: list[Any] = []
    run = _bare_run()
    run.recorder = _Bag(tmp_path / 'run.mcap', events)
    run.attach(lambda _run: _BridgeView(bridge, tmp_path / 'run.mcap', events))
    run.stop()
    assert events == ['bag closed', ('bridge stop begins', True), 'bridge stopped']
    assert run.stop_log.index('close bag') < run.stop_log.index('close viewers')
    assert {'close bag', 'close viewers'} <= set(run.stop_phase_s)  # each phase is timed
    assert all(t >= 0.0 for t in run.stop_phase_s.values())
    assert bridge.stop_timed_out  # the stuck client held the server stop: the bound was hit
    assert _finalised(tmp_path / 'run.mcap')


# A process whose stop never ends by itself: a viewer whose close() blocks for ever (and, with
# IGNORE, also ignores being cut short, as native code could). It prints where it is.
_STUCK_STOP = textwrap.dedent('''
    import sys, threading, time
    from pathlib import Path
    from rover_bag.writer import BagWriter
    from rover_bringup.config import default_config_path
    from rover_bringup.run.graph_run import GraphRun, LaunchConfig, Outcome
    from rover_bringup.run.stop import StopInterrupted, StopSignals
    IGNORE, SLOW_BAG = sys.argv[2] == 'ignore', sys.argv[2] == 'slow_bag'
    run = GraphRun(LaunchConfig(params=str(default_config_path('params.yaml')),
                                scenario=str(default_config_path('scenario_paper.yaml')),
                                quiet=True))

    class Bag:
        writer = BagWriter(Path(sys.argv[1]))

        def close(self):
            if SLOW_BAG:  # a close that lasts until the last signal came (a slow disk)
                print('bag closing', flush=True)
                while run.exit_after_phase is None:
                    time.sleep(0.01)
            self.writer.close()
            print('bag closed', flush=True)

    class Stuck:
        def close(self):
            begun = False
            while True:
                try:  # a signal from the first print on is caught here
                    if not begun:
                        begun = True
                        print('viewer close begins', flush=True)
                    threading.Event().wait()
                except StopInterrupted:
                    print('viewer close cut short', flush=True)
                    if not IGNORE:
                        raise

    run.recorder = Bag()
    run.attach(lambda _run: Stuck())
    signals = StopSignals([run])
    signals.install()
    print('running', flush=True)
    while not run.stop_signal:  # the first SIGINT ends the run (the supervision thread's look)
        time.sleep(0.01)
    run.end(Outcome.interrupted(run.stop_signal[0]))
    run.stop()
    signals.restore()
    print('stopped', run.stop_log, flush=True)
    sys.exit(run.outcome.exit_code)
''')


def _stuck_stop(bag: Path, mode: str) -> subprocess.Popen[str]:
    return subprocess.Popen([sys.executable, '-c', _STUCK_STOP, str(bag), mode],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


@pytest.mark.parametrize('ignore', [False, True], ids=['second_sigint', 'third_sigint'])
def test_sigint_always_ends_a_stuck_stop(tmp_path: Path, ignore: bool) -> None:
    proc = _stuck_stop(tmp_path / 'b.mcap', 'ignore' if ignore else 'raise')
    assert proc.stdout is not None
    lines: list[str] = []

    def expect(line: str) -> None:  # blocks on the child's output: its own progress, no timing
        got = proc.stdout.readline().strip()  # type: ignore[union-attr]
        lines.append(got)
        assert got == line, (lines, proc.stderr.read() if proc.poll() is not None else '')
    try:
        expect('running')
        proc.send_signal(signal.SIGINT)  # 1: ends the run
        expect('bag closed')  # the bag first ...
        expect('viewer close begins')  # ... then the viewer, which never returns
        proc.send_signal(signal.SIGINT)  # 2: hurries the stop, cuts the phase short
        expect('viewer close cut short')
        if ignore:
            proc.send_signal(signal.SIGINT)  # 3: exits at once
        proc.wait(timeout=WAIT_S)  # a hang detector, not a timing claim
        out, err = proc.stdout.read(), proc.stderr.read()  # type: ignore[union-attr]
    finally:
        proc.kill()
        proc.wait()
    assert proc.returncode == 130, (lines, err)
    assert 'SIGINT during the stop' in err
    if ignore:
        assert 'SIGINT again during the stop: exiting now' in err and 'stopped' not in out
    else:
        assert out.startswith('stopped') and "'close viewers cut short'" in out
    assert _finalised(tmp_path / 'b.mcap')


def test_the_last_sigint_during_the_bag_close_exits_once_the_bag_is_closed(tmp_path: Path) -> None:
    proc = _stuck_stop(tmp_path / 'b.mcap', 'slow_bag')
    assert proc.stdout is not None and proc.stderr is not None
    try:
        assert proc.stdout.readline().strip() == 'running'
        proc.send_signal(signal.SIGINT)  # 1: ends the run
        assert proc.stdout.readline().strip() == 'bag closing'
        proc.send_signal(signal.SIGINT)  # 2: hurries the stop (the bag's close goes on)
        assert 'SIGINT during the stop' in proc.stderr.readline()
        proc.send_signal(signal.SIGINT)  # 3: exits, once the bag is closed
        proc.wait(timeout=WAIT_S)  # a hang detector, not a timing claim
        out, err = proc.stdout.read(), proc.stderr.read()
    finally:
        proc.kill()
        proc.wait()
    assert proc.returncode == 130, (out, err)
    assert 'exiting once the bag is closed' in err
    assert out.strip() == 'bag closed'  # and nothing after it: no viewer close, no 'stopped'
    assert _finalised(tmp_path / 'b.mcap')
