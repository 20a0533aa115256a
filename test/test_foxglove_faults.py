"""Viewers never hold a run hostage: a stuck Foxglove client, clients that reset.

A client that subscribes and then stops reading blocks foxglove-sdk's server stop for tens
of seconds; ``FoxgloveBridge.close`` returns anyway (the stop goes on on a daemon thread,
``stop_timed_out``). Clients that reset their connection are counted (``client_errors``),
not logged. How long the close takes is measured in ``bench/faults.py``, not here.
"""
from __future__ import annotations

import json
import socket
import struct
import threading
import time
from typing import Any, Iterator

import pytest
import rclpy
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from std_msgs.msg import String

pytest.importorskip('foxglove')
sync_client = pytest.importorskip('websockets.sync.client')

from rover_bringup.foxglove_bridge import FoxgloveBridge  # noqa: E402

SUBPROTOCOL = 'foxglove.sdk.v1'
WAIT_S = 60.0  # bound on each condition wait (a hang detector, not a timing claim)


def _wait(cond: Any, what: str) -> None:
    end = time.monotonic() + WAIT_S
    while not cond():
        assert time.monotonic() < end, f'not within {WAIT_S} s: {what}'
        time.sleep(0.01)


@pytest.fixture
def graph() -> Iterator[tuple[FoxgloveBridge, Any]]:
    """Yield a bridge on a node whose publisher floods /big (200 kB strings) from a thread."""
    ctx = Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node('fox_faults', context=ctx)
    pub = node.create_publisher(String, '/big', 10)
    bridge = FoxgloveBridge(node, port=0)
    ex = SingleThreadedExecutor(context=ctx)
    ex.add_node(node)
    stop = threading.Event()

    def spin() -> None:
        msg = String(data='x' * 200_000)
        while not stop.is_set():
            pub.publish(msg)
            ex.spin_once(timeout_sec=0.001)
    spinner = threading.Thread(target=spin, daemon=True)
    spinner.start()
    try:
        yield bridge, stop
    finally:
        stop.set()
        spinner.join(timeout=10)
        bridge.close()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)


def _subscribed_client(port: int, **kwargs: Any) -> Any:
    ws = sync_client.connect(f'ws://127.0.0.1:{port}', subprotocols=[SUBPROTOCOL],
                             max_size=None, ping_interval=None, legacy=True, **kwargs)
    assert json.loads(ws.recv())['op'] == 'serverInfo'
    channels: dict[str, Any] = {}
    while '/big' not in channels:
        doc = json.loads(ws.recv())
        if doc['op'] == 'advertise':
            channels.update({c['topic']: c for c in doc['channels']})
    ws.send(json.dumps({'op': 'subscribe', 'subscriptions': [
        {'id': 1, 'channelId': channels['/big']['id']}]}))
    return ws


def test_a_client_that_stops_reading_does_not_hold_the_close(graph: Any) -> None:
    bridge, stop = graph
    _subscribed_client(bridge.port, max_queue=1)  # reads one frame into its queue, then no more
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
        ws = _subscribed_client(bridge.port)
        ws.recv()  # a message frame: the server is sending to this client
        ws.socket.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack('ii', 1, 0))
        ws.socket.close()  # an abrupt reset (RST), as a killed viewer
    _wait(lambda: bridge.stats()['client_errors'] - before >= 20, '20 resets counted')
    err = capfd.readouterr().err
    assert 'Connection reset' not in err and 'Broken pipe' not in err, err
