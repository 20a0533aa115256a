"""Foxglove WebSocket clients that misbehave, and a bridge to aim them at.

Shared by test_foxglove_faults.py and bench/faults.py: :func:`subscribed_client` connects
and subscribes to topics (then the caller may stop reading); :func:`reset` drops a
connection with a TCP RST, as a killed viewer does; :func:`flooding_bridge` is a
:class:`rover_bringup.foxglove_bridge.FoxgloveBridge` on a node that floods /big.
"""
from __future__ import annotations

import json
import socket
import struct
import threading
from contextlib import contextmanager
from typing import Any, Iterator, Sequence

SUBPROTOCOL = 'foxglove.sdk.v1'


def subscribed_client(port: int, topics: Sequence[str] | None = ('/big',),
                      **kwargs: Any) -> Any:
    """Connect to the bridge on ``port`` and subscribe to ``topics`` (None: every topic).

    With ``topics=None`` it subscribes to the channels advertised in the first advertise
    message. ``kwargs`` go to ``websockets.sync.client.connect`` (``max_queue=1``: a client
    that reads one frame and then no more).
    """
    from websockets.sync import client as sync_client
    ws = sync_client.connect(f'ws://127.0.0.1:{port}', subprotocols=[SUBPROTOCOL],
                             max_size=None, ping_interval=None, legacy=True, **kwargs)
    assert json.loads(ws.recv())['op'] == 'serverInfo'
    channels: dict[str, Any] = {}
    while not channels if topics is None else not set(topics) <= set(channels):
        doc = json.loads(ws.recv())
        if doc['op'] == 'advertise':
            channels.update({c['topic']: c for c in doc['channels']})
    wanted = list(channels) if topics is None else list(topics)
    ws.send(json.dumps({'op': 'subscribe', 'subscriptions': [
        {'id': i + 1, 'channelId': channels[t]['id']} for i, t in enumerate(wanted)]}))
    return ws


def reset(ws: Any) -> None:
    """Drop the client's connection abruptly (RST, no close handshake)."""
    ws.socket.setsockopt(socket.SOL_SOCKET, socket.SO_LINGER, struct.pack('ii', 1, 0))
    ws.socket.close()


@contextmanager
def flooding_bridge() -> Iterator[tuple[Any, threading.Event]]:
    """Yield (a bridge on a free port, an event that stops its flood of 200 kB strings on /big)."""
    import rclpy
    from rclpy.context import Context
    from rclpy.executors import SingleThreadedExecutor
    from std_msgs.msg import String

    from rover_bringup.foxglove_bridge import FoxgloveBridge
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
