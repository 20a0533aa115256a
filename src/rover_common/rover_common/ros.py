"""rclpy support shared by the rover nodes: parameters from ParamSpecs, QoS, input checks, main().

This is the only module of rover_common that imports rclpy; the cores never do.
"""
from __future__ import annotations

import ctypes
import gc
import importlib
import math
import os
import signal
import sys
import time
from typing import Any, Callable, Iterable, Mapping, Sequence

import rclpy
from rcl_interfaces.msg import ParameterDescriptor, SetParametersResult
from rclpy.exceptions import ParameterException
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.task import Future
from rclpy.signals import SignalHandlerOptions
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from rclpy.clock import Clock as RosClock, ClockType
from rclpy.duration import Duration
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String

from rover_common import graph, intruders, messages
from rover_common.codec import stamp_to_ns
from rover_common.messages import ABSURD, BadMessage, finite_values
from rover_common.params import ParamError, ParamSpec, resolve
from rover_common.sync import ExactTimeSynchronizer

# QoS (issue 10): what a publisher offers and what a subscription requests differ on purpose.
#
# Offered by every per-step publisher: reliable, transient-local, keep-last 1000 (90 s of
# simulated steps). Transient-local lets a late-joining transient-local reader (a recorder
# started mid-run, `ros2 bag record` adapting to the offer) get the recent history; a
# volatile subscriber matches it too (offered durability >= requested).
STEP_QOS = QoSProfile(reliability=ReliabilityPolicy.RELIABLE,
                      durability=DurabilityPolicy.TRANSIENT_LOCAL,
                      history=HistoryPolicy.KEEP_LAST, depth=1000)
# Requested by every subscription: reliable, *volatile*, keep-last 1000 -- it accepts any
# reliable publisher: `ros2 topic pub` with its defaults (reliable, volatile, depth 10), a
# robot driver, `ros2 bag play`. The depth lets a reader outside the lockstep chain (monitor,
# recorder) fall far behind without losing messages. Lockstep determinism does not rely on
# history: the simulator takes step 0 only after the start barrier (ReadyAnnouncer,
# StartBarrier), when every input of every node is matched on both sides.
STEP_SUB_QOS = QoSProfile(reliability=ReliabilityPolicy.RELIABLE,
                          durability=DurabilityPolicy.VOLATILE,
                          history=HistoryPolicy.KEEP_LAST, depth=1000)
# The clock topic: the same pair as the step topics.
CLOCK_QOS, CLOCK_SUB_QOS = STEP_QOS, STEP_SUB_QOS

# The offered/requested pair of each QoS kind of the graph table (rover_common.graph).
QOS: dict[str, tuple[QoSProfile, QoSProfile]] = {
    'step': (STEP_QOS, STEP_SUB_QOS),
    'clock': (CLOCK_QOS, CLOCK_SUB_QOS),
}

# Topic names are relative (issue 10): in the default namespace '/' they resolve to the
# names of the topic table ('rover/odometry' -> '/rover/odometry'); `-r __ns:=/rover1` moves
# a whole rover ('/rover1/rover/odometry'), `-r rover/odometry:=/wheel/odom` remaps one input.
# The clock is relative too ('clock' -> '/clock' in '/', '/rover1/clock' in '/rover1'): each
# lockstep simulator drives its own rover's clock. rclpy's use_sim_time time source listens
# on the absolute '/clock'; in a namespace add `-r /clock:=clock` (CLOCK_REMAP_ARGS).
CLOCK_TOPIC = graph.topic('clock').name
CLOCK_NAME = graph.default_name('clock')
CLOCK_REMAP_ARGS = ('-r', f'{CLOCK_NAME}:={CLOCK_TOPIC}')

# Start barrier (see StartBarrier): every node that must not miss step 0 publishes its
# name here, latched, once each of its subscriptions is matched to a publisher. Relative:
# each namespace (rover) has its own barrier. This internal topic alone keeps
# transient-local on both sides (an announcement must reach a simulator that starts later).
READY_TOPIC = graph.topic('ready').name
READY_QOS = QoSProfile(reliability=ReliabilityPolicy.RELIABLE,
                       durability=DurabilityPolicy.TRANSIENT_LOCAL,
                       history=HistoryPolicy.KEEP_LAST, depth=1)
READY_SUB_QOS = QoSProfile(reliability=ReliabilityPolicy.RELIABLE,
                           durability=DurabilityPolicy.TRANSIENT_LOCAL,
                           history=HistoryPolicy.KEEP_LAST, depth=100)
QOS['ready'] = (READY_QOS, READY_SUB_QOS)
# The barrier's conditions must hold this long without a break (ours): the graph cache that
# writers_matched() reads learns of a new reader endpoint a little after the reader's node
# has been discovered, so a condition met at one poll can still miss a reader; a full
# fresh-clone suite once stalled at step 0 that way (a volatile reader never got step 0).
BARRIER_SETTLE_S = 0.5
MAX_CLOCK_JUMP_NS = 60 * 1_000_000_000  # a /clock tick this far past the last one is ignored
MAX_HELD = 1000  # ours: inputs stamped ahead of the clock a node holds (the subscription depth)
PARENT_PID_ENV = 'ROVER_PARENT_PID'

MAP_FRAME = graph.MAP
__all__ = ['ABSURD', 'BadMessage', 'finite_values']  # re-exported from rover_common.messages


def message_class(type_name: str) -> Any:
    """``'geometry_msgs/msg/PoseStamped'`` -> the rclpy message class."""
    package, _, name = type_name.partition('/msg/')
    return getattr(importlib.import_module(f'{package}.msg'), name)


def _ros_value(v: Any) -> Any:
    return list(v) if isinstance(v, (list, tuple)) else v


def _is_ready_topic(resolved: str) -> bool:
    return resolved == '/' + READY_TOPIC or resolved.endswith('/' + READY_TOPIC)


def all_matched(subscriptions: Iterable[Any]) -> bool:
    """Tell whether every subscription has at least one matched publisher."""
    subs = [s for s in subscriptions if not _is_ready_topic(s.topic_name)]
    return bool(subs) and all(s.get_publisher_count() > 0 for s in subs)


def writers_matched(node: Node) -> bool:
    """Tell whether each of ``node``'s publishers is matched to every known subscriber.

    Every subscriber the graph knows of on its topic counts (the writer side of the match,
    which volatile delivery needs).
    """
    for pub in node.publishers:
        topic = pub.topic_name
        if _is_ready_topic(topic) or topic in ('/rosout', '/parameter_events'):
            continue
        if pub.get_subscription_count() < node.count_subscribers(topic):
            return False
    return True


class ReadyAnnouncer:
    """Start barrier, subscriber side: publish ``name`` on READY_TOPIC (latched) once ``ready()``.

    Polled on the steady clock every ``period_s`` until it holds once. ``ready`` is normally
    ``lambda: all_matched(node.subscriptions)``: each input is matched to its publisher, so
    nothing published from then on is missed -- with transient-local or volatile QoS.
    """

    def __init__(self, node: Node, name: str, ready: Callable[[], bool],
                 period_s: float = 0.05, settle_s: float | None = None) -> None:
        self.node, self.name, self._ready = node, name, ready
        self.announced = False
        self.settle_s = BARRIER_SETTLE_S if settle_s is None else settle_s
        self._since: float | None = None
        self._pub = node.create_publisher(String, READY_TOPIC, READY_QOS)
        self._timer = node.create_timer(period_s, self._poll,
                                        clock=RosClock(clock_type=ClockType.STEADY_TIME))

    def _poll(self) -> None:
        if self.announced:
            return
        try:
            ok = self._ready()
        except Exception:  # noqa: BLE001 - context going down
            return
        if not ok:
            self._since = None  # must hold for settle_s without a break
            return
        now = time.monotonic()
        if self._since is None:
            self._since = now
        if now - self._since >= self.settle_s:
            self.announced = True
            self._pub.publish(String(data=self.name))
            self._timer.cancel()


class StartBarrier:
    """Start barrier, source side: which of the ``expected`` node names have announced ready."""

    def __init__(self, node: Node, expected: Iterable[str]) -> None:
        self.expected = frozenset(n for n in expected if n)
        self.seen: set[str] = set()
        if self.expected:
            node.create_subscription(String, READY_TOPIC, lambda m: self.seen.add(m.data),
                                     READY_SUB_QOS)

    def missing(self) -> list[str]:
        return sorted(self.expected - self.seen)


def die_with_parent() -> None:
    """Have this process SIGKILLed when the launcher that started it dies.

    Only when started by the launcher (PARENT_PID_ENV set): the kill comes even when the
    launcher dies by SIGKILL (Linux ``prctl(PR_SET_PDEATHSIG)``); exit now if it has
    already died. Elsewhere a no-op.
    """
    want = os.environ.get(PARENT_PID_ENV)
    if not want or not sys.platform.startswith('linux'):
        return
    pr_set_pdeathsig = 1
    try:
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(pr_set_pdeathsig, int(signal.SIGKILL), 0, 0, 0)
    except (OSError, AttributeError):  # pragma: no cover - not glibc
        return
    if str(os.getppid()) != want:  # the parent died before prctl took effect
        os._exit(1)


class RoverNode(Node):
    """A graph node (rover_common.graph entry ``NODE``): ParamSpecs, counted topics, stats.

    Subclasses set ``NODE`` (their graph-table name) and ``LIVE`` (the parameters that may
    change while running), and implement ``validate(values)`` (build a candidate core, raise
    on invalid values) and ``apply_live(values)``. A parameter change is validated in the
    on-set callback and applied in the post-set callback, once accepted.

    Topics come from the graph table by key: :meth:`advertise` and :meth:`publish` send
    serialized CDR (``rover_common.messages``) and count ``published``; :meth:`subscribe`
    takes raw CDR, decodes it with the topic's codec, checks it, calls the handler with
    ``(stamp_ns, value)`` and counts ``handled``; a message that fails is dropped and counted
    in ``dropped`` (keyed by the topic's default-namespace name), never killing the node.

    Every input is also checked against the step clock: once a /clock tick has been seen, a
    message stamped after the newest tick is not (yet) the step being computed. It is held
    (at most MAX_HELD, at most MAX_CLOCK_JUMP_NS ahead; beyond, dropped) and taken once the
    clock has passed its step, unless a message of the same topic and stamp comes in its
    step's time first: that one is taken and the held one dropped, so a future-stamped fake
    cannot take the place of the real message of a later step, and a node that was paused
    loses nothing when its backlog comes in another order than it was sent (a DDS repair of
    what it missed can deliver a step's data before its clock tick). Array inputs with an
    ``array_limit`` in the table longer than that parameter are dropped.
    ``ANNOUNCE_READY`` nodes join the start barrier (ReadyAnnouncer).
    """

    NODE: str = ''
    LIVE: frozenset[str] = frozenset()
    STAMP_HORIZON = True
    ANNOUNCE_READY = True

    def __init__(self, **kwargs: Any) -> None:
        self.entry = graph.node(self.NODE)
        super().__init__(self.entry.name, **kwargs)
        self.specs: Sequence[ParamSpec] = self.entry.param_specs()
        self._warn_last: dict[str, float] = {}
        self.published: dict[str, int] = {}
        self.handled: dict[str, int] = {}
        self.dropped: dict[str, int] = {}
        self._pubs: dict[str, Any] = {}
        self.running = False
        self.stopped = False
        self.clock_ns: int | None = None
        # Foreign publishers on this node's topics (rover_common.intruders): resolved topic ->
        # graph key of every topic watched, what is foreign there now, messages taken meanwhile
        self._watched: dict[str, str] = {}
        self.foreign: dict[str, list[str]] = {}
        self.foreign_seen: dict[str, list[str]] = {}
        self.foreign_messages: dict[str, int] = {}
        for spec in intruders.GUARD_SPECS:
            self.declare_parameter(spec.name, spec.default, ParameterDescriptor(
                description=f'{spec.description} [{spec.source}]'))
        self.foreign_mode = str(self.get_parameter('foreign_publishers').value)
        if self.foreign_mode not in intruders.FOREIGN_MODES:
            raise ParamError(f'foreign_publishers must be one of '
                             f'{", ".join(intruders.FOREIGN_MODES)}, got {self.foreign_mode!r}')
        self._guard_timer = self.create_timer(intruders.FOREIGN_CHECK_PERIOD_S,
                                              self.check_foreign,
                                              clock=RosClock(clock_type=ClockType.STEADY_TIME))
        # inputs stamped ahead of the clock, in arrival order: (topic, stamp) -> take it
        self._held: dict[tuple[str, int], Callable[[], None]] = {}
        if self.STAMP_HORIZON:
            self._clock_sub = self.create_subscription(Clock, CLOCK_TOPIC, self._on_clock,
                                                       CLOCK_SUB_QOS, raw=True)
            self._watched[self._clock_sub.topic_name] = 'clock'
        if self.ANNOUNCE_READY:
            self.ready = ReadyAnnouncer(self, self.entry.name, lambda: self.running
                                        and all_matched(self.subscriptions)
                                        and writers_matched(self))
        for spec in self.specs:
            try:
                self.declare_parameter(spec.name, _ros_value(spec.default), ParameterDescriptor(
                    description=f'{spec.description} [{spec.source}]'))
            except ParameterException as exc:  # e.g. an override of the wrong ROS type
                raise ParamError(f'{spec.name}: {exc}') from exc
        self.values = self._read_values()
        self.validate(self.values)  # raises at start-up: the node refuses to start
        self._pending: dict[str, Any] | None = None
        self.add_on_set_parameters_callback(self._on_set)
        self.add_post_set_parameters_callback(self._post_set)

    # -- parameters -------------------------------------------------------------------
    def _read_values(self, changes: Mapping[str, Any] | None = None) -> dict[str, Any]:
        raw = {s.name: self.get_parameter(s.name).value for s in self.specs}
        raw.update(changes or {})
        return resolve(self.specs, raw)

    def _on_set(self, params: list[Parameter]) -> SetParametersResult:
        """Validate a change (nothing is applied here)."""
        names = {s.name for s in self.specs}
        changes = {p.name: p.value for p in params if p.name in names}
        self._pending = None
        if not changes:
            return SetParametersResult(successful=True)
        if self.running:
            frozen = sorted(set(changes) - self.LIVE)
            if frozen:
                live = ', '.join(sorted(self.LIVE)) or 'none'
                return SetParametersResult(successful=False, reason=(
                    f'{", ".join(frozen)} cannot change while the node is running '
                    f'(live parameters: {live}); restart the node'))
        try:
            candidate = self._read_values(changes)
            self.validate(candidate)
        except (ParamError, ValueError) as exc:
            self.get_logger().warning(f'rejected parameter change {changes}: {exc}')
            return SetParametersResult(successful=False, reason=str(exc))
        self._pending = candidate
        return SetParametersResult(successful=True)

    def _post_set(self, params: list[Parameter]) -> None:
        """Apply a change that ``_on_set`` accepted."""
        candidate, self._pending = self._pending, None
        if candidate is not None:
            self.values = candidate
            try:
                self.apply_live(candidate)
            except (ValueError, ArithmeticError, OSError) as exc:  # e.g. an edited scenario
                self.get_logger().error(f'accepted parameter change not applied: {exc}')

    def validate(self, values: Mapping[str, Any]) -> None:  # pragma: no cover - overridden
        """Build a candidate core from ``values``; raise ParamError/ValueError if invalid."""
        raise NotImplementedError

    def apply_live(self, values: Mapping[str, Any]) -> None:
        """Apply accepted live changes (default: nothing is live)."""

    # -- topics -----------------------------------------------------------------------
    def advertise(self, key: str) -> None:
        """Create the publisher of graph topic ``key`` (its type and offered QoS)."""
        t = graph.topic(key)
        pub = self.create_publisher(message_class(t.type), t.name, QOS[t.qos][0])
        self._pubs[key] = (pub, t.default_name)
        self.published.setdefault(t.default_name, 0)
        self._watched[pub.topic_name] = key

    def wait_for_delivery(self, timeout_s: float = 1.0) -> bool:
        """Wait (at most ``timeout_s``) until reliable subscribers acked all that was published.

        A node that ends a run and exits (the simulator, ``end_run``) calls this first, so that
        its last messages reach their readers instead of dying with the process. True when all
        were acknowledged in time.
        """
        end = time.monotonic() + timeout_s
        acked = True
        for pub, _ in self._pubs.values():
            left = end - time.monotonic()
            if left <= 0.0:
                return False
            acked = bool(pub.wait_for_all_acked(Duration(nanoseconds=int(left * 1e9)))) and acked
        return acked

    def publish(self, key: str, data: bytes) -> None:
        """Publish serialized CDR ``data`` on topic ``key`` and count it."""
        pub, name = self._pubs[key]
        pub.publish(data)
        self.published[name] += 1

    def subscribe(self, key: str, handler: Callable[[int, Any], None], *,
                  topic_name: str | None = None) -> Any:
        """Subscribe to topic ``key`` (raw CDR); ``handler(stamp_ns, value)`` gets it decoded.

        ``topic_name`` reads the topic's type under another name (a node parameter that
        points at the robot's topic); its counters are then keyed by that name.
        """
        t = graph.topic(key)
        decode = messages.CODECS[key].decode
        name = t.default_name if topic_name is None else '/' + topic_name.lstrip('/')
        # the table's array limit, when this node has that parameter (tools may not)
        limit = t.array_limit if t.array_limit in self.values else None

        def take(stamp_ns: int, value: Any) -> None:
            try:
                if limit is not None:
                    n = self.values[limit]
                    if len(value) > n:
                        raise BadMessage(f'{len(value)} entries, more than {limit} = {n}')
                handler(stamp_ns, value)
            except BadMessage as exc:
                self.drop(name, str(exc), shown=resolved)
                return
            except (ValueError, ArithmeticError) as exc:  # a core rejected the values
                self.drop(name, f'rejected by the core: {exc}', shown=resolved)
                return
            self.handled[name] = self.handled.get(name, 0) + 1

        def callback(data: bytes) -> None:
            if resolved in self.foreign:  # taken while a foreign publisher is on the topic
                self.foreign_messages[resolved] = self.foreign_messages.get(resolved, 0) + 1
                if self.foreign_mode == 'refuse':
                    self.drop(name, intruders.describe(resolved, self.foreign[resolved]) +
                              ' (foreign_publishers: refuse)', shown=resolved)
                    return
            try:
                stamp_ns, value = decode(data)
            except BadMessage as exc:
                self.drop(name, str(exc), shown=resolved)
                return
            if self._ahead_of_clock(name, stamp_ns, lambda: take(stamp_ns, value),
                                    shown=resolved):
                return
            if self._held.pop((name, stamp_ns), None) is not None:
                self.drop(name, f'a message stamped {stamp_ns * 1e-9:.3f} s before its step '
                                f'was replaced by the one in its step\'s time', shown=resolved)
            take(stamp_ns, value)
        sub = self.create_subscription(message_class(t.type), topic_name or t.name, callback,
                                       QOS[t.qos][1], raw=True)
        resolved = sub.topic_name  # after namespace and remapping, as the user sees it
        self._watched[resolved] = key
        return sub

    sync: Any = None  # an ExactTimeSynchronizer, for nodes that use offer()

    def advertise_outputs(self) -> None:
        """Advertise every output of this node's graph entry."""
        for key in self.entry.outputs:
            self.advertise(key)

    def match_inputs(self) -> None:
        """Subscribe to every input of the graph entry, matched by exact stamp (:meth:`offer`).

        The synchroniser keeps as many incomplete steps as a subscription keeps messages
        (``STEP_SUB_QOS.depth``): one input may lag the others by that many steps (a bag
        played faster than the graph computes, a loaded machine) without a step being lost.
        """
        self.sync = ExactTimeSynchronizer(self.entry.inputs, queue_size=STEP_SUB_QOS.depth)
        for key in self.entry.inputs:
            self.subscribe(key, lambda t_ns, value, key=key: self.offer(key, t_ns, value))

    def step(self, t_ns: int, group: Mapping[str, Any]) -> None:  # pragma: no cover
        """Compute one step from its matched inputs (nodes that use offer())."""
        raise NotImplementedError

    def offer(self, key: str, t_ns: int, value: Any) -> None:
        """Add one decoded input to ``self.sync``; ``self.step`` every group it completes.

        For nodes whose inputs are matched by exact stamp (an ``ExactTimeSynchronizer`` over
        their input keys); a stale or duplicate stamp raises BadMessage (the message is
        dropped and counted).
        """
        status, groups = self.sync.add(key, t_ns, value)
        if status != 'ok':
            raise BadMessage(f'{key} stamp {t_ns * 1e-9:.3f} s is {status}')
        for stamp, group in groups:
            self.step(stamp, group)

    # -- run state --------------------------------------------------------------------
    def stats(self) -> dict[str, Any]:
        """Counters: messages published, handled and dropped per topic (default names).

        Also every foreign publisher seen on this node's topics (resolved names) and the
        messages taken while one was there.
        """
        return {'node': self.entry.name, 'published': dict(self.published),
                'handled': dict(self.handled), 'dropped': dict(self.dropped),
                'foreign_publishers': {t: list(v) for t, v in self.foreign_seen.items()},
                'foreign_messages': dict(self.foreign_messages)}

    # -- foreign publishers -----------------------------------------------------------
    def check_foreign(self) -> None:
        """Look at the publishers of every topic this node reads or writes (steady timer).

        A new foreign publisher is logged once as an error, naming the topic and the node,
        and :meth:`on_foreign` is called; one that has gone is logged too.
        """
        ns = self.get_namespace()
        for topic, key in self._watched.items():
            try:
                infos = self.get_publishers_info_by_topic(topic)
            except Exception:  # noqa: BLE001 - the context is going down
                return
            found = intruders.foreign_publishers(
                key, [intruders.Endpoint(i.node_name, i.node_namespace) for i in infos], ns)
            before = self.foreign.get(topic, [])
            if found and found != before:
                self.foreign[topic] = found
                seen = self.foreign_seen.setdefault(topic, [])
                seen += [f for f in found if f not in seen]
                self.get_logger().error(intruders.describe(topic, found) + (
                    '; its messages are refused' if self.foreign_mode == 'refuse' else ''))
                self.on_foreign(topic, found)
            elif not found and before:
                del self.foreign[topic]
                self.get_logger().warning(f'the foreign publisher on {topic} has gone')

    def on_foreign(self, topic: str, foreign: list[str]) -> None:
        """React to a new foreign publisher (default: the log line and counters only)."""

    def stop(self) -> None:
        """Stop stepping: inputs are still received, nothing more is computed or published."""
        self.stopped = True

    # -- bad input --------------------------------------------------------------------
    def warn_limited(self, key: str, text: str, period_s: float = 2.0, *,
                     shown: str | None = None) -> None:
        """Log a warning at most once per ``period_s`` for ``key`` (named ``shown``)."""
        now = time.monotonic()
        if now - self._warn_last.get(key, -math.inf) >= period_s:
            self._warn_last[key] = now
            n = self.dropped.get(key)
            self.get_logger().warning(
                text if n is None else f'{text} (dropped {n} so far on {shown or key})')

    def drop(self, key: str, reason: str, *, shown: str | None = None) -> None:
        """Count a dropped message on ``key`` and warn (rate-limited).

        The counters keep the table's name (``key``); the warning names the topic as the
        user sees it (``shown``: resolved after namespace and remapping).
        """
        self.dropped[key] = self.dropped.get(key, 0) + 1
        self.warn_limited(key, f'dropping message on {shown or key}: {reason}', shown=shown)

    def _on_clock(self, msg: Any) -> None:
        """Take a /clock tick: serialized CDR (the subscription) or a Clock message."""
        if isinstance(msg, (bytes, bytearray, memoryview)):
            try:
                t = messages.CODECS['clock'].decode(msg)[0]
            except BadMessage as exc:
                self.drop(CLOCK_NAME, str(exc), shown=self._clock_sub.topic_name)
                return
        else:
            t = stamp_to_ns(msg.clock.sec, msg.clock.nanosec)
        if self.clock_ns is not None and t > self.clock_ns + MAX_CLOCK_JUMP_NS:
            self.drop(CLOCK_NAME, f'tick {t * 1e-9:.3f} s jumps more than '
                                  f'{MAX_CLOCK_JUMP_NS * 1e-9:.0f} s past '
                                  f'{self.clock_ns * 1e-9:.3f} s',
                      shown=self._clock_sub.topic_name)
            return
        self.clock_ns = t if self.clock_ns is None else max(self.clock_ns, t)
        if self._held:  # what the clock has passed, in arrival order
            passed = [k for k in self._held if k[1] < t]
            for key in passed:
                self._held.pop(key)()

    def _ahead_of_clock(self, name: str, stamp_ns: int, take: Callable[[], None], *,
                        shown: str | None = None) -> bool:
        """Hold (or drop) an input stamped after the newest tick; whether it was."""
        clock = self.clock_ns
        if not self.STAMP_HORIZON or clock is None or stamp_ns <= clock:
            return False
        if stamp_ns > clock + MAX_CLOCK_JUMP_NS or len(self._held) >= MAX_HELD:
            self.drop(name, f'stamp {stamp_ns * 1e-9:.3f} s is ahead of the clock '
                            f'({clock * 1e-9:.3f} s): not the current step', shown=shown)
        else:
            self._held.setdefault((name, stamp_ns), take)  # the first one of its step
        return True


def make_executor(context: Any = None) -> Any:
    """EventsExecutor when this rclpy has it (much lower latency), else SingleThreadedExecutor."""
    try:
        from rclpy.experimental import EventsExecutor
        return EventsExecutor(context=context)
    except (ImportError, AttributeError, TypeError):
        return SingleThreadedExecutor(context=context)


def run_node(factory: Callable[[], Node], args: Sequence[str] | None = None) -> int:
    """Run a node as the standard Jazzy main: init, spin, clean shutdown.

    The shutdown is clean on Ctrl-C, SIGTERM and external shutdown.

    SIGINT and SIGTERM only set a flag that the spin loop checks (rclpy's own handlers are
    off): a KeyboardInterrupt raised inside a callback that the executor's native loop runs
    surfaces as a pybind11 error or a callback exception with a traceback, not a clean exit.
    """
    die_with_parent()
    rclpy.init(args=args, signal_handler_options=SignalHandlerOptions.NO)
    stop: list[int] = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda signum, _frame: stop.append(signum))
    try:
        node = factory()
    except (ParamError, ValueError) as exc:
        print(f'error: invalid parameters: {exc}', file=sys.stderr)
        rclpy.try_shutdown()
        return 2
    node.get_logger().info(f'{node.get_name()} is up')
    executor = make_executor()
    executor.add_node(node)
    try:
        # EventsExecutor.spin() does not return on shutdown in this rclpy; a never-completed
        # future with a timeout runs the native loop and still notices shutdown.
        never = Future()
        # a node that ends its run itself (the simulator's ``end_run``) sets ``run_over``
        while rclpy.ok() and not stop and not getattr(node, 'run_over', False):
            executor.spin_until_future_complete(never, timeout_sec=0.1)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown(timeout_sec=1.0) if hasattr(executor, 'shutdown') else None
        node.destroy_node()
        rclpy.try_shutdown()
    gc.freeze()  # the process ends: its last garbage collection need not walk what is left
    return int(getattr(node, 'exit_code', 0))
