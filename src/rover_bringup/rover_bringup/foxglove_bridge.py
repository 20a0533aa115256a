"""Live view: the graph's topics over the Foxglove WebSocket protocol (``foxglove-sdk``).

    ros2 run rover_bringup foxglove_bridge [--ros-args -p port:=8765 -p address:=127.0.0.1]
    python -m rover_bringup.launcher --foxglove [PORT]          # the same bridge, in-process

Like ``foxglove_bridge`` (the C++ ROS 2 bridge), every topic is relayed as the raw CDR bytes
the publisher sent -- the subscriptions are ``raw=True``, nothing is deserialised or
re-serialised in Python -- on a channel with message encoding ``cdr`` and a ``ros2msg``
schema: the full message definition text, built by :mod:`rover_bag.schema` exactly
as the recorder writes it into bags. Foxglove decodes the bytes itself, so any message type
whose interface files are installed works.

Topics are discovered from the ROS graph every ``discovery_period_s`` (steady clock) and
advertised as soon as they have a publisher; a topic with several types, or a type whose
definition is not installed, is skipped with a warning. The subscription QoS follows the
publishers' offer (reliable only if every publisher is reliable) and is always volatile with
a short queue: a live view wants the newest data, not history, and never holds the graph
back. A channel with no client subscribed costs only the check ``has_sinks()``. Log time =
the bridge node's clock (simulated time when ``use_sim_time`` is true, as in the launcher).
"""
from __future__ import annotations

import logging
import sys
import threading
from typing import Any, Callable, Iterable, Mapping

import foxglove
from foxglove import Channel, Schema
from rclpy.clock import Clock, ClockType
from rclpy.node import Node
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy

from rover_bag.reader import BagError, get_message_class
from rover_bag.schema import (
    SCHEMA_ENCODING,
    SchemaError,
    message_definition,
    normalize_type_name,
)
from rover_common.params import ParamSpec
from rover_common.ros import RoverNode, run_node

DEFAULT_PORT = 8765  # the Foxglove app's default for "Foxglove WebSocket"
# ours: the longest a bridge's close waits for foxglove-sdk's server stop. The stop takes
# 1-3 ms without a stuck client (2 CPU hogs on 2 cores), but blocks for as long as a client
# that stopped reading keeps its socket open; past this the stop finishes on a daemon thread
# (which the process exit does not wait for) and the run goes on shutting down
STOP_TIMEOUT_S = 0.5
BRIDGE_SPECS = (
    ParamSpec(
        name='port',
        default=DEFAULT_PORT,
        description='Foxglove WebSocket port (0 = any free port)',
    ),
    ParamSpec(
        name='address', default='127.0.0.1', description="interface to listen on ('0.0.0.0' = all)"
    ),
    ParamSpec(
        name='topics', default='', description="comma-separated topics to relay ('' = every topic)"
    ),
    ParamSpec(
        name='discovery_period_s',
        default=0.5,
        description='graph discovery period [s] (steady clock)',
    ),
    ParamSpec(
        name='queue_depth',
        default=10,
        description='subscription queue per topic (volatile, keep-last)',
    ),
)


class BridgeError(Exception):
    """The bridge cannot start (port in use, bad option)."""


class _ClientNoise(logging.Handler):
    """Counts foxglove-sdk's per-client connection errors instead of logging them.

    A client that resets its connection makes the SDK log an error per session (``Error
    receiving from client ...: Connection reset by peer``, ``Broken pipe``); those are the
    client's business, so they become the counter ``client_errors`` (``FoxgloveBridge.stats``).
    The handler sits on the SDK's top logger (``foxglove``, which its module loggers propagate
    to) and passes every other record on to stderr.
    """

    NOISE = ('error receiving from client', 'error sending to client', 'broken pipe',
             'connection reset', 'os error 32', 'os error 104')

    def __init__(self) -> None:
        super().__init__()
        self.client_errors = 0
        self.passed = logging.StreamHandler(sys.stderr)

    def emit(self, record: logging.LogRecord) -> None:
        text = record.getMessage().lower()
        if any(n in text for n in self.NOISE):
            self.client_errors += 1
            return
        self.passed.emit(record)


_NOISE = _ClientNoise()
_SDK_LOG = logging.getLogger('foxglove')
_SDK_LOG.addHandler(_NOISE)
_SDK_LOG.propagate = False


def _is_hidden(name: str) -> bool:
    return any(part.startswith('_') for part in name.split('/') if part)


class FoxgloveBridge:
    """Relays the topics of ``node``'s graph to a foxglove-sdk WebSocket server.

    The node is spun by the caller (its executor); the server runs on foxglove-sdk's own
    threads. ``topics``: names to relay (None = all discovered, hidden ones excluded).
    """

    def __init__(self, node: Node, *, port: int = DEFAULT_PORT, host: str = '127.0.0.1',
                 topics: Iterable[str] | None = None, discovery_period_s: float = 0.5,
                 queue_depth: int = 10, server_name: str = 'rover graph') -> None:
        if not 0 <= int(port) <= 65535:
            raise BridgeError(f'port must be in 0..65535, got {port}')
        if discovery_period_s <= 0 or queue_depth <= 0:
            raise BridgeError('discovery_period_s and queue_depth must be > 0')
        self.node = node
        self.wanted = None if topics is None else frozenset(t for t in topics if t)
        self.queue_depth = int(queue_depth)
        self.context = foxglove.Context()  # own context: channels of this bridge only
        try:
            self.server = foxglove.start_server(name=server_name, host=host, port=int(port),
                                                context=self.context, supported_encodings=['cdr'])
        except Exception as exc:  # foxglove raises RuntimeError-like errors from Rust
            raise BridgeError(
                f'cannot start the Foxglove WebSocket server on {host}:{port}: {exc}'
            ) from exc
        self.channels: dict[str, Channel] = {}
        self.types: dict[str, str] = {}
        self.relayed: dict[str, int] = {}
        self._subs: dict[str, Any] = {}
        self._skipped: set[str] = set()
        self._closed = False
        self.stop_timed_out = False
        self.discover()
        self._timer = node.create_timer(discovery_period_s, self.discover,
                                        clock=Clock(clock_type=ClockType.STEADY_TIME))

    @property
    def port(self) -> int:
        """The TCP port the server listens on."""
        return int(self.server.port)

    def discover(self) -> None:
        """Bridge every (wanted) topic of the graph not bridged yet."""
        if self._closed:
            return
        try:
            names_types = self.node.get_topic_names_and_types()
        except Exception:  # noqa: BLE001 - context going down
            return
        for name, types in names_types:
            if name in self._subs or name in self._skipped:
                continue
            if self.wanted is not None:
                if name not in self.wanted:
                    continue
            elif _is_hidden(name):
                continue
            try:
                if self.node.count_publishers(name) == 0:
                    continue  # only subscribers so far: nothing to relay (looked at again later)
            except Exception:  # noqa: BLE001
                return
            if len(types) != 1:
                self._skip(name, f'it has several types {types}')
                continue
            self._bridge(name, normalize_type_name(types[0]))

    def _skip(self, name: str, why: str) -> None:
        self._skipped.add(name)
        self.node.get_logger().warning(f'not relaying {name} to Foxglove: {why}')

    def _bridge(self, name: str, type_name: str) -> None:
        try:
            msg_type = get_message_class(type_name)
            definition = message_definition(type_name)
        except (BagError, SchemaError) as exc:
            self._skip(name, str(exc))
            return
        channel = Channel(name, message_encoding='cdr', context=self.context,
                          schema=Schema(name=type_name, encoding=SCHEMA_ENCODING,
                                        data=definition.encode('utf-8')))
        try:
            endpoints = list(self.node.get_publishers_info_by_topic(name))
        except Exception:  # noqa: BLE001
            endpoints = []
        reliable = bool(endpoints) and all(e.qos_profile.reliability == ReliabilityPolicy.RELIABLE
                                           for e in endpoints)
        qos = QoSProfile(
            history=HistoryPolicy.KEEP_LAST,
            depth=self.queue_depth,
            durability=DurabilityPolicy.VOLATILE,
            reliability=ReliabilityPolicy.RELIABLE if reliable else ReliabilityPolicy.BEST_EFFORT,
        )
        self.channels[name] = channel
        self.types[name] = type_name
        self.relayed[name] = 0
        self._subs[name] = self.node.create_subscription(
            msg_type, name, self._relay(name, channel), qos, raw=True
        )

    def _relay(self, name: str, channel: Channel) -> Callable[[bytes], None]:
        clock = self.node.get_clock()

        def callback(data: bytes) -> None:
            if self._closed or not channel.has_sinks():
                return
            channel.log(bytes(data), log_time=clock.now().nanoseconds)
            self.relayed[name] += 1
        return callback

    def stats(self) -> dict[str, Any]:
        """Messages relayed per topic, client connection errors, whether a stop timed out."""
        return {'relayed': dict(self.relayed), 'client_errors': _NOISE.client_errors,
                'stop_timed_out': self.stop_timed_out}

    def close(self, timeout_s: float = STOP_TIMEOUT_S) -> None:
        """Stop the server and drop the subscriptions, in at most about ``timeout_s``.

        Idempotent. A client that stopped reading holds foxglove-sdk's server stop for as
        long as it keeps its socket open: the stop then goes on on a daemon thread,
        ``stop_timed_out`` is set and one line on stderr says so, and the caller is not held.
        The line is printed, not logged: an rclpy logger call costs 0.7-1 s under load (its
        caller lookup, ``inspect.getframeinfo``), more than the wait itself.
        """
        if self._closed:
            return
        self._closed = True
        for resource in [self._timer, *self._subs.values()]:
            try:
                if resource is self._timer:
                    self.node.destroy_timer(resource)
                else:
                    self.node.destroy_subscription(resource)
            except Exception:  # noqa: BLE001 - teardown must not raise
                pass
        stopper = threading.Thread(target=self._stop_server, name='foxglove-stop', daemon=True)
        stopper.start()
        stopper.join(timeout_s)
        if stopper.is_alive():
            self.stop_timed_out = True
            print(f'[{self.node.get_name()}] Foxglove server stop still blocked after '
                  f'{timeout_s:.1f} s (a client stopped reading); left to finish in the '
                  f'background', file=sys.stderr, flush=True)

    def _stop_server(self) -> None:
        for channel in self.channels.values():
            try:
                channel.close()
            except Exception:  # noqa: BLE001 - teardown must not raise
                pass
        try:
            self.server.stop()
        except Exception:  # noqa: BLE001
            pass


def bridge_from_values(node: Node, values: Mapping[str, Any]) -> FoxgloveBridge:
    """Return a bridge on ``node`` configured by resolved BRIDGE_SPECS values."""
    topics = [t.strip() for t in values['topics'].split(',') if t.strip()]
    return FoxgloveBridge(
        node,
        port=values['port'],
        host=values['address'],
        topics=topics or None,
        discovery_period_s=values['discovery_period_s'],
        queue_depth=values['queue_depth'],
    )


def validate_values(values: Mapping[str, Any]) -> None:
    """Raise ValueError for resolved BRIDGE_SPECS values no bridge can run with."""
    if not 0 <= values['port'] <= 65535:
        raise ValueError(f'port must be in 0..65535, got {values["port"]}')
    if values['discovery_period_s'] <= 0 or values['queue_depth'] <= 0:
        raise ValueError('discovery_period_s and queue_depth must be > 0')


class FoxgloveBridgeNode(RoverNode):
    """The stand-alone bridge node (graph tool ``foxglove_bridge``)."""

    NODE = 'foxglove_bridge'

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        try:
            self.bridge = bridge_from_values(self, self.values)
        except BridgeError as exc:
            raise ValueError(str(exc)) from exc
        url = f'ws://{self.values["address"]}:{self.bridge.port}'
        self.get_logger().info(f'Foxglove WebSocket on {url}')
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        """Check the bridge's values (port, periods)."""
        validate_values(values)

    def destroy_node(self) -> None:
        """Close the WebSocket server, then the node."""
        bridge = getattr(self, 'bridge', None)
        if bridge is not None:
            bridge.close()
        super().destroy_node()


def main(args: list[str] | None = None) -> int:
    """Stand-alone bridge node (``ros2 run rover_bringup foxglove_bridge``)."""
    return run_node(FoxgloveBridgeNode, args)


if __name__ == '__main__':
    sys.exit(main())
