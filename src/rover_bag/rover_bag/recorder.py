"""rclpy recorder: serialized subscriptions streamed into a :class:`BagWriter`.

Like ``ros2 bag record`` (Jazzy):

* subscriptions are ``raw=True``: the CDR bytes go to the file untouched;
* log time = ``received_timestamp`` of the rmw message info (node clock when
  ``use_sim_time`` is true), publish time = ``source_timestamp`` -- the default log-time
  policy, ``RecorderOptions(log_time='receive')``; ``log_time='stamp'`` is ours (below);
* subscription QoS adapts to the publishers' offers (reliable / transient_local only if
  every publisher offers it); ``offered_qos_profiles`` = the publishers' QoS, and
  ``topic_type_hash`` = the publishers' ``TopicEndpointInfo.topic_type_hash`` when they
  agree, else the hash from the installed type-description JSON;
* topics are given explicitly (``name`` or ``name:pkg/msg/Type``) and/or discovered
  from the graph every ``discovery_period_s`` (``all_topics``).

In-process use (the node is spun by the caller's executor, or by the recorder's own
thread)::

    rec = Recorder.create('bags/run.mcap', ['/odom', '/cmd_vel'], context=ctx)
    rec.spin_in_background()
    ...
    rec.close()
    counts = rec.counts()                 # per topic: messages in the file
    if rec.write_error:                   # 'cannot write to PATH: No space left on device'
        lost = rec.lost_to_write_errors   # taken from DDS, not in the file

Log-time policies (:data:`LOG_TIME_POLICIES`):

* ``'receive'`` (rosbag2's convention): when the message reached the recorder. With
  ``use_sim_time`` that is the recorder's own /clock, which lags the graph by however many
  ticks its executor has not taken yet, so a message of step k can get the time of step
  k-3 or k+4, consecutive steps can share one log time, and a player's gaps follow the
  recorder's load instead of the run.
* ``'stamp'`` (ours): the message's own time -- ``header.stamp`` of a type whose first
  field is a ``std_msgs/Header``, the value of a type whose first field is a
  ``builtin_interfaces/Time`` (``rosgraph_msgs/Clock``) -- kept monotone per bag: a message
  whose stamp is older than the newest log time written so far (it came late) gets that
  newest time. A message without a stamp (another type, a zero stamp) gets the newest log
  time too (its receive time while nothing has been written yet); a stamp more than
  ``stamp_jump_limit_s`` past the newest log time is not trusted (logged once per topic,
  written at the newest time). In a graph whose messages carry their step's time this
  puts every message at its step's sim time: the log times follow the graph's causal
  order and a player reproduces the steps' timing exactly. The bag stays rosbag2-readable
  (a log time is any nanosecond count); at equal log times messages keep the order they
  were received in, and :class:`~rover_bag.player.Player` plays the clock topic first.
  Stamps must all be on one time axis (a sim-time graph, or a wall-clock one).

A failure to start (an unwritable path, a full disk, bad options) raises
:class:`RecorderError` (one line, naming the path) and leaves no file behind. A write error
later does not raise: the first one is kept (:attr:`Recorder.write_error`), recording stops,
and every message taken from then on -- and those of the chunk that could not be written --
is counted in :attr:`Recorder.lost_to_write_errors`. It is logged twice in all: when it
happens, and on :meth:`Recorder.close` with the count. The file keeps its complete chunks;
``--recover`` reads exactly :meth:`Recorder.counts` messages from it.
"""

from __future__ import annotations

import heapq
import os
import threading
import time
from dataclasses import dataclass, field
from typing import Any, Iterable, Mapping, Union

import rclpy
from rclpy.clock import Clock, ClockType
from rclpy.context import Context
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile,
                       ReliabilityPolicy)
from rclpy.subscription import Subscription
from rclpy.topic_endpoint_info import TopicEndpointInfo

from .qos import QosProfile
from .reader import BagError, get_message_class
from .schema import SchemaError, normalize_type_name
from .strict_yaml import one_line
from .bag_dir import open_writer
from .stamps import is_stamped, stamp_ns_of
from .writer import TopicInfo, WriterError, WriterOptions

__all__ = [
    'LOG_TIME_POLICIES',
    'Recorder',
    'RecorderError',
    'RecorderOptions',
    'TopicSpec',
    'profile_from_rclpy',
    'stamp_ns_of',
]

LOG_TIME_POLICIES = ('receive', 'stamp')  # RecorderOptions.log_time

TopicSpec = Union[Mapping[str, Union[str, type, None]], Iterable[str]]


def destroy_own_node(node: Node) -> None:
    """Detach a node from its executor and destroy it; quiet if the context is already gone."""
    try:
        executor = node.executor
        if executor is not None:
            executor.remove_node(node)
        node.destroy_node()
    except Exception:  # noqa: BLE001 - teardown must not raise
        pass


class RecorderError(Exception):
    """The recorder cannot be configured or started (one line, of bounded length)."""

    def __init__(self, message: object) -> None:
        super().__init__(one_line(message))


@dataclass(frozen=True, kw_only=True)
class RecorderOptions:
    """How a recorder subscribes and writes: QoS depth, discovery, writer options."""

    all_topics: bool = False
    include_hidden: bool = False
    exclude: tuple[str, ...] = ()
    discovery_period_s: float = 0.25
    qos_depth: int = 100
    wait_for_publishers: bool = False  # subscribe a topic only when a publisher is known
    log_time: str = 'receive'  # LOG_TIME_POLICIES: rosbag2's receive time, or the stamp (ours)
    stamp_jump_limit_s: float = 60.0  # 'stamp': a stamp this far past the newest is not used
    writer: WriterOptions = field(default_factory=WriterOptions)

    def __post_init__(self) -> None:
        if self.log_time not in LOG_TIME_POLICIES:
            raise RecorderError(f'log_time must be one of {", ".join(LOG_TIME_POLICIES)}, '
                                f'got {self.log_time!r}')
        if not self.stamp_jump_limit_s > 0:
            raise RecorderError(f'stamp_jump_limit_s must be > 0, got {self.stamp_jump_limit_s}')
        if self.discovery_period_s <= 0:
            raise RecorderError(f'discovery_period_s must be > 0, got {self.discovery_period_s}')
        if self.qos_depth <= 0:
            raise RecorderError(f'qos_depth must be > 0, got {self.qos_depth}')


def profile_from_rclpy(qos: QoSProfile) -> QosProfile:
    """Return the recorded form of an rclpy QoS profile."""
    return QosProfile(
        history=HistoryPolicy(qos.history).name.lower(),
        depth=int(qos.depth),
        reliability=ReliabilityPolicy(qos.reliability).name.lower(),
        durability=DurabilityPolicy(qos.durability).name.lower(),
        deadline_ns=qos.deadline.nanoseconds,
        lifespan_ns=qos.lifespan.nanoseconds,
        liveliness=LivelinessPolicy(qos.liveliness).name.lower(),
        liveliness_lease_duration_ns=qos.liveliness_lease_duration.nanoseconds,
        avoid_ros_namespace_conventions=bool(qos.avoid_ros_namespace_conventions),
    )


def _type_name_of(value: str | type | None) -> str | None:
    if value is None:
        return None
    if isinstance(value, str):
        return normalize_type_name(value)
    module = value.__module__.split('.')  # e.g. geometry_msgs.msg._pose_stamped
    return f'{module[0]}/{module[1]}/{value.__name__}'


def _parse_topics(topics: TopicSpec) -> dict[str, str | None]:
    out: dict[str, str | None] = {}
    try:
        if isinstance(topics, Mapping):
            for name, value in topics.items():
                out[name] = _type_name_of(value)
        else:
            for spec in topics:
                name, sep, type_name = spec.partition(':')
                out[name] = normalize_type_name(type_name) if sep else None
    except SchemaError as exc:
        raise RecorderError(str(exc)) from exc
    for name in out:
        if not name.startswith('/'):
            raise RecorderError(f'topic {name!r} must be an absolute name (start with "/")')
    return out


def _is_hidden(name: str) -> bool:
    return any(part.startswith('_') for part in name.split('/') if part)


class Recorder:
    """Record topics of ``node``'s graph into one ``.mcap`` file."""

    def __init__(self, node: Node, path: str | os.PathLike[str], topics: TopicSpec = (), *,
                 options: RecorderOptions = RecorderOptions(),
                 _own_node: bool = False) -> None:
        self.node = node
        self._options = options
        self._wanted = _parse_topics(topics)
        if not self._wanted and not options.all_topics:
            raise RecorderError('nothing to record: give topics or all_topics=True')
        self._own_node = _own_node
        self._lock = threading.Lock()
        self._closing = False
        self._closed = False
        self._subs: dict[str, Subscription] = {}
        self._types: dict[str, str] = {}
        self._skipped: set[str] = set()
        self._counts: dict[str, int] = {}
        self._thread: threading.Thread | None = None
        self._executor: SingleThreadedExecutor | None = None
        self._stop = threading.Event()
        self._error_logged = False
        self._dropped_logged: set[str] = set()
        self._stamped: dict[str, bool] = {}  # topic -> its type starts with a stamp
        self._batching = False  # take_pending() has been called: callbacks hold (see there)
        self._held: list[tuple[int, str, str, bytes, Any]] = []
        self._newest_log_ns: int | None = None  # 'stamp': the newest log time written
        self._jump_logged: set[str] = set()
        try:
            self._writer = open_writer(path, options=options.writer)  # x.mcap or a bag dir
        except WriterError as exc:
            raise RecorderError(str(exc)) from exc
        self.path = self._writer.path
        try:
            self._use_sim_time = bool(node.get_parameter('use_sim_time').value)
            for name, type_name in self._wanted.items():
                if type_name is not None:
                    self._subscribe(name, type_name)
            self._discover()
            # Steady clock: with use_sim_time a ROS-time timer would depend on /clock reaching
            # this node, and discovery and flushing must not wait for simulated time.
            self._timer = node.create_timer(options.discovery_period_s, self._on_timer,
                                            clock=Clock(clock_type=ClockType.STEADY_TIME))
        except BaseException:
            self._writer.discard()  # a recorder that did not start leaves no file
            for sub in self._subs.values():
                node.destroy_subscription(sub)
            raise

    @classmethod
    def create(cls, path: str | os.PathLike[str], topics: TopicSpec = (), *,
               context: Context | None = None, node_name: str = 'rover_recorder',
               options: RecorderOptions = RecorderOptions()) -> Recorder:
        """Make a recorder with its own node (destroyed by :meth:`close`)."""
        node = rclpy.create_node(node_name, context=context)
        try:
            return cls(node, path, topics, options=options, _own_node=True)
        except BaseException:
            node.destroy_node()
            raise

    # -- public ---------------------------------------------------------------------
    def counts(self) -> dict[str, int]:
        """Messages in the file (or its open chunk) per subscribed topic; not those lost."""
        with self._lock:
            out = dict(self._counts)
        out.update({k: v for k, v in self._writer.counts().items() if k in out})
        return out

    @property
    def write_error(self) -> str | None:
        """The first write error (``'cannot write to PATH: reason'``); None if there is none."""
        return self._writer.write_error

    @property
    def lost_to_write_errors(self) -> int:
        """Messages taken from DDS that are not in the file because of :attr:`write_error`."""
        return self._writer.lost_messages

    def lost_counts(self) -> dict[str, int]:
        """:attr:`lost_to_write_errors` per topic (topics with losses only)."""
        return {k: v for k, v in self._writer.lost_counts().items() if v}

    def unmatched(self) -> list[str]:
        """Wanted topics not yet subscribed, or subscribed without a matched publisher.

        With ``all_topics`` (nothing named), the discovered topics. Empty = nothing
        published from now on can be missed (the start barrier waits for this).
        """
        names = set(self._wanted) | set(self._subs)
        out = []
        for name in sorted(names):
            sub = self._subs.get(name)
            try:
                if sub is None or sub.get_publisher_count() == 0:
                    out.append(name)
            except Exception:  # noqa: BLE001 - context going down
                out.append(name)
        return out if names else ['(no topic discovered yet)']

    def topics(self) -> dict[str, str]:
        """Return the subscribed topics and their types."""
        with self._lock:
            return dict(self._types)

    def add_metadata(self, name: str, data: Mapping[str, str]) -> None:
        """Store a metadata record (e.g. ``'rover_run'``: params/scenario text) in the bag."""
        try:
            self._writer.add_metadata(name, data)
        except WriterError as exc:
            raise RecorderError(str(exc)) from exc
        self._note_write_error()

    def spin_in_background(self) -> None:
        """Spin the recorder's node in a daemon thread with its own executor."""
        if self._thread is not None:
            return
        self._executor = SingleThreadedExecutor(context=self.node.context)
        self._executor.add_node(self.node)
        executor = self._executor

        def run() -> None:
            try:
                while not self._stop.is_set() and self.node.context.ok():
                    # the executor waits for the first message (or the timer); the rest of
                    # what is queued is taken in one batch (take_pending)
                    executor.spin_once(timeout_sec=0.05)
                    self.take_pending()
            except (ExternalShutdownException, KeyboardInterrupt):
                pass

        self._thread = threading.Thread(target=run, name='rover_recorder', daemon=True)
        self._thread.start()

    def close(self) -> None:
        """Stop recording and finalise the file (summary + rosbag2 metadata); idempotent."""
        with self._lock:
            if self._closing:
                return
            self._closing = True
        self._stop.set()
        if self._thread is not None:
            self._thread.join(timeout=5.0)
        if self._thread is None or not self._thread.is_alive():
            try:
                self.take_pending()  # what DDS delivered but no spin took yet is written too
            except Exception as exc:  # noqa: BLE001 - the file must still be finalised
                self.node.get_logger().error(f'while taking the last messages: {exc}')
        with self._lock:
            self._closed = True
        # Every topic asked for is in the file, even one whose publisher died (or never
        # came) before the recorder subscribed: its type is known, its count is 0.
        known = {n: t for n, t in self._wanted.items() if t is not None}
        known.update(self.topics())
        for name, type_name in known.items():
            try:
                if not self._writer.has_topic(name):
                    self._register(name, type_name)
            except (RecorderError, WriterError, SchemaError):
                pass
        try:
            self._writer.close()
        finally:
            self._teardown()
        self._note_write_error()
        if self.write_error is not None:
            kept = sum(self.counts().values())
            self._log_error(f'{self.write_error}: {self.lost_to_write_errors} messages lost, '
                            f'{kept} in the file (read it with --recover)')

    def _note_write_error(self) -> None:
        """Log the first write error once, when it is first seen."""
        if self._error_logged or self._writer.write_error is None:
            return
        self._error_logged = True
        self._log_error(f'{self._writer.write_error}; recording stops, further messages are '
                        f'counted as lost')

    def _log_error(self, text: str) -> None:
        try:
            self.node.get_logger().error(text)
        except Exception:  # noqa: BLE001 - the node may be destroyed already
            pass

    def __enter__(self) -> Recorder:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    def take_pending(self, limit: int = 100_000) -> int:
        """Write every message already in the subscriptions' queues, in order of reception.

        No waiting: what DDS holds now is taken (at most ``limit`` per topic). Returns how
        many messages were taken. Call it after each ``spin_once`` of the recorder's node,
        from the thread that spins it (:meth:`spin_in_background` and ``recorder_node`` do):
        the executor's per-message cost alone lets a fast lockstep graph outrun the recorder
        until its queues overflow. :meth:`close` calls it too, so close a recorder that a
        caller's executor spins from that executor's thread, or after it has stopped.

        Once it has been called, a message the executor hands to the subscription's callback
        is held until the next call and written in the same merge: the executor picks the
        first message by subscription, not by reception, so written at once it could come
        before older messages still queued on other topics.
        """
        self._batching = True
        held, self._held = self._held, []
        per_topic: list[list[tuple[int, str, str, bytes, Any]]] = [held]
        for name, sub in list(self._subs.items()):
            type_name = self._types.get(name, '')
            queue: list[tuple[int, str, str, bytes, Any]] = []
            for _ in range(limit):
                try:
                    with sub.handle:
                        taken = sub.handle.take_message(sub.msg_type, sub.raw)
                except Exception:  # noqa: BLE001 - context going down: nothing more to take
                    break
                if taken is None:
                    break
                data, info = taken
                queue.append((int(info.get('received_timestamp') or 0), name, type_name,
                              data, info))
            per_topic.append(queue)
        # merged by reception time; each topic's messages keep the order DDS handed them over
        # in (a resent sample can carry a later reception time than the one after it)
        count = 0
        for _, name, type_name, data, info in heapq.merge(*per_topic, key=lambda m: m[0]):
            self._on_message(name, type_name, data, info)
            count += 1
        return count - len(held)

    # -- internals ------------------------------------------------------------------
    def _stamp_log_time(self, name: str, data: bytes, received_ns: int) -> int:
        """Return the 'stamp' policy's log time of one message (monotone per bag)."""
        newest = self._newest_log_ns
        stamp = stamp_ns_of(data) if self._stamped.get(name) else None
        if stamp is not None and newest is not None and \
                stamp > newest + int(self._options.stamp_jump_limit_s * 1e9):
            if name not in self._jump_logged:
                self._jump_logged.add(name)
                self.node.get_logger().warning(
                    f'{name}: stamp {stamp * 1e-9:.3f} s is more than '
                    f'{self._options.stamp_jump_limit_s:g} s past the bag\'s newest log time '
                    f'{newest * 1e-9:.3f} s; writing it at that time (once per topic)')
            stamp = None
        if stamp is None:
            log_time = received_ns if newest is None else newest
        else:
            log_time = stamp if newest is None else max(stamp, newest)
        self._newest_log_ns = log_time
        return log_time

    def _teardown(self) -> None:
        if self._executor is not None:
            try:
                self._executor.remove_node(self.node)
                self._executor.shutdown(timeout_sec=1.0)
            except Exception:  # context may already be shut down by a signal
                pass
        for sub in list(self._subs.values()):
            try:
                self.node.destroy_subscription(sub)
            except Exception:
                pass
        try:
            self.node.destroy_timer(self._timer)
        except Exception:
            pass
        if self._own_node:
            destroy_own_node(self.node)

    def _on_timer(self) -> None:
        if self._closed:
            return
        self._discover()
        self._writer.flush_if_due()
        self._note_write_error()

    def _discover(self) -> None:
        for name, types in self.node.get_topic_names_and_types():
            if name in self._subs or name in self._skipped:
                continue
            if name in self._wanted:
                expected = self._wanted[name]
            elif self._options.all_topics:
                if name in self._options.exclude or (
                        _is_hidden(name) and not self._options.include_hidden):
                    continue
                expected = None
            else:
                continue
            if len(types) != 1:
                self._skip(name, f'it has several types {types}')
                continue
            type_name = normalize_type_name(types[0])
            if expected is not None and expected != type_name:
                self._skip(name, f'its type is {type_name}, not {expected}')
                continue
            self._subscribe(name, type_name)

    def _skip(self, name: str, why: str) -> None:
        self._skipped.add(name)
        self.node.get_logger().warning(f'not recording {name}: {why}')

    def _publishers(self, name: str) -> list[TopicEndpointInfo]:
        try:
            return list(self.node.get_publishers_info_by_topic(name))
        except Exception:  # context shut down
            return []

    def _subscribe(self, name: str, type_name: str) -> None:
        try:
            msg_type = get_message_class(type_name)
        except BagError as exc:
            self._skip(name, str(exc))
            return
        endpoints = self._publishers(name)
        if not endpoints and self._options.wait_for_publishers:
            # Subscribe only once a publisher is known, so the QoS can follow its offer: a
            # transient-local publisher then replays the history a late subscriber missed
            # (multi-process graphs start before discovery has finished). Retried by _discover.
            return
        qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=self._options.qos_depth)
        if endpoints and not all(e.qos_profile.reliability == ReliabilityPolicy.RELIABLE
                                 for e in endpoints):
            qos.reliability = ReliabilityPolicy.BEST_EFFORT
        if endpoints and all(e.qos_profile.durability == DurabilityPolicy.TRANSIENT_LOCAL
                             for e in endpoints):
            qos.durability = DurabilityPolicy.TRANSIENT_LOCAL
        with self._lock:
            self._types[name] = type_name
            self._counts[name] = 0
        if endpoints:
            try:
                self._register(name, type_name, endpoints)
            except WriterError as exc:
                with self._lock:
                    del self._types[name], self._counts[name]
                self._skip(name, str(exc))
                return

        self._stamped[name] = is_stamped(msg_type)

        def callback(data: bytes, info: Mapping[str, Any]) -> None:
            if self._batching:
                self._held.append((int(info.get('received_timestamp') or 0), name, type_name,
                                   data, info))
            else:
                self._on_message(name, type_name, data, info)

        self._subs[name] = self.node.create_subscription(msg_type, name, callback, qos, raw=True)
        self.node.get_logger().info(f'recording {name} [{type_name}]')

    def _register(self, name: str, type_name: str,
                  endpoints: list[TopicEndpointInfo] | None = None) -> None:
        if endpoints is None:
            endpoints = self._publishers(name)
        hashes = {str(e.topic_type_hash) for e in endpoints} - {'INVALID'}
        self._writer.add_topic(TopicInfo(
            name=name, type=type_name,
            offered_qos_profiles=tuple(profile_from_rclpy(e.qos_profile) for e in endpoints),
            type_description_hash=hashes.pop() if len(hashes) == 1 else ''))

    def _on_message(self, name: str, type_name: str, data: bytes,
                    info: Mapping[str, Any]) -> None:
        if self._closed:
            return
        if self._use_sim_time:
            log_time = self.node.get_clock().now().nanoseconds
        else:
            log_time = int(info.get('received_timestamp') or 0) or time.time_ns()
        publish_time = int(info.get('source_timestamp') or 0) or log_time
        if self._options.log_time == 'stamp':
            log_time = self._stamp_log_time(name, data, log_time)
        try:
            if not self._writer.has_topic(name):
                self._register(name, type_name)
            self._writer.write(name, data, log_time_ns=log_time, publish_time_ns=publish_time)
        except (WriterError, RecorderError, SchemaError) as exc:
            if not self._closed and name not in self._dropped_logged:
                self._dropped_logged.add(name)  # once per topic, not per message
                self.node.get_logger().error(f'dropping messages on {name}: {exc}')
            return
        if not self._error_logged and self._writer.write_error is not None:
            self._note_write_error()
