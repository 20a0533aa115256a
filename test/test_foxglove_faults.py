"""Viewers never hold a run hostage: a stuck Foxglove client, clients that reset.

A client that subscribes and then stops reading blocks foxglove-sdk's server stop for tens
of seconds; ``FoxgloveBridge.close`` returns anyway (the stop goes on on a daemon thread,
``stop_timed_out``). Clients that reset their connection are counted (``client_errors``),
not logged. How long the close takes is measured in ``bench/faults.py``, not here.
"""
from __future__ import annotations

import threading
import time
from typing import Any, Iterator

import pytest

pytest.importorskip('foxglove')
pytest.importorskip('websockets.sync.client')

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
