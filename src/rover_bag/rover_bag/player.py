"""rclpy player: republish the serialized messages of a bag with the recorded timing.

Like ``ros2 bag play`` (Jazzy):

* messages are published as recorded bytes (``Publisher.publish(bytes)`` is rclpy's
  ``publish_raw``), in log-time order, at ``bag start + offset + (wall elapsed * rate)``
  measured on ``time.monotonic()``; waits are sliced (<= 50 ms) so stop/Ctrl-C is prompt;
* at equal log times the clock topic goes first, then the others in file order (ours;
  rosbag2 leaves ties unordered): a bag whose log times are the messages' stamps
  (``RecorderOptions(log_time='stamp')``) holds /clock tick k and step k's messages at one
  log time, and a node on ``use_sim_time`` must see the tick before the step's data;
* publisher QoS = the recorded ``offered_qos_profiles`` when all offers agree on the
  compatibility-relevant policies (history reset to keep_last 10), else rclpy defaults;
* ``clock_hz > 0``: the clock topic (``clock_topic``, ``/clock`` by default) -- the recorded
  one is replayed if the bag has it, otherwise ``rosgraph_msgs/Clock`` is synthesised at
  ``clock_hz`` from the playback time (the log-time axis).
"""

from __future__ import annotations

import os
import threading
import time
from dataclasses import dataclass
from typing import Any, Iterable, Iterator

import rclpy
from rclpy.context import Context
from rclpy.duration import Duration
from rclpy.node import Node
from rclpy.publisher import Publisher
from rclpy.qos import (DurabilityPolicy, HistoryPolicy, LivelinessPolicy, QoSProfile,
                       ReliabilityPolicy)
from rosgraph_msgs.msg import Clock

from .qos import INFINITE_NS, QosProfile
from .reader import BagError, BagMessage, BagReader, get_message_class
from .recorder import destroy_own_node
from .strict_yaml import one_line

__all__ = [
    'CLOCK_TOPIC',
    'PlayOptions',
    'PlayStats',
    'Player',
    'PlayerError',
    'clock_first',
    'profile_to_rclpy',
]

CLOCK_TOPIC = '/clock'  # the default clock topic (PlayOptions.clock_topic), as ros2 bag play
_MAX_SLEEP_S = 0.05
_MAX_TIED = 10_000  # messages of one log time that clock_first holds back at most


class PlayerError(Exception):
    """Invalid playback options (bag problems are :class:`BagError`); one line."""

    def __init__(self, message: object) -> None:
        super().__init__(one_line(message))


@dataclass(frozen=True, kw_only=True)
class PlayOptions:
    """How a bag is played: rate, loop, topic filter, clock, waits."""

    rate: float = 1.0
    loop: bool = False
    topics: tuple[str, ...] | None = None  # None: all topics
    start_offset_s: float = 0.0
    clock_hz: float = 0.0  # > 0: publish the clock (recorded, or synthesised at this rate)
    clock_topic: str = CLOCK_TOPIC  # the clock's topic, recorded and published
    wait_for_subscribers_s: float = 0.0  # bounded wait for every publisher to be matched
    ack_timeout_s: float = 1.0  # at the end, bounded wait for reliable subscribers' acks
    recover: bool = False  # read a bag without summary (killed recorder)

    def __post_init__(self) -> None:
        if not self.rate > 0:
            raise PlayerError(f'rate must be > 0, got {self.rate}')
        if self.start_offset_s < 0:
            raise PlayerError(f'start offset must be >= 0, got {self.start_offset_s}')
        if self.clock_hz < 0:
            raise PlayerError(f'clock rate must be >= 0, got {self.clock_hz}')
        if self.wait_for_subscribers_s < 0 or self.ack_timeout_s < 0:
            raise PlayerError('wait_for_subscribers_s and ack_timeout_s must be >= 0')
        if not self.clock_topic or self.clock_topic.endswith('/') or ' ' in self.clock_topic:
            raise PlayerError(f'clock topic {self.clock_topic!r} is not a topic name')


@dataclass(frozen=True, kw_only=True)
class PlayStats:
    """What a playback did: messages per topic, loops, wall time."""

    published: dict[str, int]
    clock_published: int  # synthesised clock messages
    loops: int
    wall_s: float
    stopped: bool  # True if stopped early (stop(), shutdown)


def profile_to_rclpy(profile: QosProfile, *, depth: int = 10) -> QoSProfile:
    """Return the rclpy QoS profile of a recorded offered profile (keep-last ``depth``)."""
    def enum(cls: Any, name: str) -> Any:
        return cls.SYSTEM_DEFAULT if name in ('unknown', '') else cls[name.upper()]

    qos = QoSProfile(history=HistoryPolicy.KEEP_LAST, depth=depth,
                     reliability=enum(ReliabilityPolicy, profile.reliability),
                     durability=enum(DurabilityPolicy, profile.durability),
                     liveliness=enum(LivelinessPolicy, profile.liveliness),
                     avoid_ros_namespace_conventions=profile.avoid_ros_namespace_conventions)
    for attr, ns in (('deadline', profile.deadline_ns), ('lifespan', profile.lifespan_ns),
                     ('liveliness_lease_duration', profile.liveliness_lease_duration_ns)):
        if 0 < ns < INFINITE_NS:
            setattr(qos, attr, Duration(nanoseconds=ns))
    return qos


def _playback_qos(profiles: tuple[QosProfile, ...]) -> QoSProfile:
    if not profiles:
        return QoSProfile(depth=10)

    def key(p: QosProfile) -> tuple[object, ...]:
        return (p.reliability, p.durability, p.deadline_ns, p.liveliness,
                p.liveliness_lease_duration_ns)

    if all(key(p) == key(profiles[0]) for p in profiles):
        return profile_to_rclpy(profiles[0])
    return QoSProfile(depth=10)


def clock_first(messages: Iterable[BagMessage], clock_topic: str,
                limit: int = _MAX_TIED) -> Iterator[BagMessage]:
    """Yield ``messages`` (in log-time order) with, at each log time, ``clock_topic``'s first.

    The others keep their order. At most ``limit`` messages of one log time are held back;
    beyond, they go out as they come.
    """
    held: list[BagMessage] = []
    log_time: int | None = None
    for message in messages:
        if message.log_time_ns != log_time:
            yield from held
            held = []
            log_time = message.log_time_ns
        if message.topic == clock_topic:
            yield message
        elif len(held) < limit:
            held.append(message)
        else:
            yield from held
            held = [message]
    yield from held


class Player:
    """Publish a bag's messages on ``node``. :meth:`play` blocks; :meth:`stop` ends it."""

    def __init__(self, node: Node, bag: str | os.PathLike[str] | BagReader, *,
                 options: PlayOptions = PlayOptions(), _own_node: bool = False) -> None:
        self.node = node
        self._options = options
        self._own_node = _own_node
        self._reader = (
            bag if isinstance(bag, BagReader) else BagReader(bag, recover=options.recover)
        )
        self._stop = threading.Event()
        self._publishers: dict[str, Publisher] = {}
        self._clock_pub: Publisher | None = None
        info = self._reader.info
        names = {t.name for t in info.topics}
        selected = set(names if options.topics is None else options.topics)
        missing = selected - names
        if missing:
            node.get_logger().warning(f'topics not in the bag: {sorted(missing)}')
        clock_topic = options.clock_topic
        recorded_clock = clock_topic in names
        if options.clock_hz > 0 and recorded_clock:
            selected.add(clock_topic)
        for topic in info.topics:
            if topic.name not in selected:
                continue
            try:
                msg_type = get_message_class(topic.type)
            except BagError as exc:
                node.get_logger().warning(f'not playing {topic.name}: {exc}')
                continue
            self._publishers[topic.name] = node.create_publisher(
                msg_type, topic.name, _playback_qos(topic.offered_qos_profiles))
        if options.clock_hz > 0 and not recorded_clock:
            self._clock_pub = node.create_publisher(Clock, clock_topic, QoSProfile(depth=10))

    @classmethod
    def create(cls, bag: str | os.PathLike[str] | BagReader, *, context: Context | None = None,
               node_name: str = 'rover_player', options: PlayOptions = PlayOptions()) -> Player:
        """Make a player with its own node (destroyed by :meth:`close`)."""
        node = rclpy.create_node(node_name, context=context)
        try:
            return cls(node, bag, options=options, _own_node=True)
        except BaseException:
            node.destroy_node()
            raise

    @property
    def topics(self) -> tuple[str, ...]:
        """The topics this player publishes."""
        return tuple(self._publishers)

    def stop(self) -> None:
        """Ask the playback to stop (from any thread)."""
        self._stop.set()

    def close(self) -> None:
        """Stop, join the playback and destroy the player's own node."""
        self._stop.set()
        for pub in list(self._publishers.values()) + (
                [self._clock_pub] if self._clock_pub else []):
            try:
                self.node.destroy_publisher(pub)
            except Exception:  # context may be shut down already
                pass
        self._publishers.clear()
        self._clock_pub = None
        self._reader.close()
        if self._own_node:
            destroy_own_node(self.node)

    def __enter__(self) -> Player:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- playback -------------------------------------------------------------------
    def _running(self) -> bool:
        return not self._stop.is_set() and self.node.context.ok()

    def wait_for_subscribers(self, timeout_s: float) -> bool:
        """Bounded wait until every publisher has at least one matched subscription."""
        deadline = time.monotonic() + timeout_s
        pubs = list(self._publishers.values()) + ([self._clock_pub] if self._clock_pub else [])
        while self._running():
            if all(p.get_subscription_count() > 0 for p in pubs):
                return True
            if time.monotonic() >= deadline:
                return False
            time.sleep(0.01)
        return False

    def play(self) -> PlayStats:
        """Play (once, or until stopped with ``loop``); returns what was published."""
        opts = self._options
        if opts.wait_for_subscribers_s > 0:
            self.wait_for_subscribers(opts.wait_for_subscribers_s)
        info = self._reader.info
        base_ns = info.start_ns + int(opts.start_offset_s * 1e9)
        published = {name: 0 for name in self._publishers}
        clock_count = 0
        loops = 0
        wall0 = time.monotonic()
        stopped = False
        while True:
            t0 = time.monotonic()
            next_clock = t0
            for message in self._messages(base_ns):
                target = t0 + (message.log_time_ns - base_ns) / 1e9 / opts.rate
                # Wait for the message's due time, publishing a synthesised clock meanwhile.
                while True:
                    if not self._running():
                        stopped = True
                        break
                    now = time.monotonic()
                    if self._clock_pub is not None and now >= next_clock:
                        self._publish_clock(base_ns + int((now - t0) * opts.rate * 1e9))
                        clock_count += 1
                        next_clock += 1.0 / opts.clock_hz
                        if next_clock < now:
                            next_clock = now + 1.0 / opts.clock_hz
                        continue
                    if now >= target:
                        break
                    wake = min(target, next_clock) if self._clock_pub is not None else target
                    time.sleep(min(max(wake - now, 0.0), _MAX_SLEEP_S))
                if stopped:
                    break
                try:
                    self._publishers[message.topic].publish(message.data)
                except Exception:
                    if not self.node.context.ok():
                        stopped = True
                        break
                    raise
                published[message.topic] += 1
            loops += 1
            if stopped or not opts.loop or not any(published.values()):
                break
        wall_s = time.monotonic() - wall0
        if not stopped and opts.ack_timeout_s > 0:
            # Do not let the caller tear the publishers down before the last messages landed.
            for pub in self._publishers.values():
                pub.wait_for_all_acked(Duration(nanoseconds=int(opts.ack_timeout_s * 1e9)))
        return PlayStats(published=published, clock_published=clock_count, loops=loops,
                         wall_s=wall_s, stopped=stopped)

    def _messages(self, base_ns: int) -> Iterator[BagMessage]:
        if not self._publishers:
            return iter(())
        return clock_first(self._reader.messages(self._publishers, start_ns=base_ns),
                           self._options.clock_topic)

    def _publish_clock(self, ns: int) -> None:
        assert self._clock_pub is not None
        msg = Clock()
        msg.clock.sec, msg.clock.nanosec = divmod(max(ns, 0), 1_000_000_000)
        self._clock_pub.publish(msg)
