"""rclpy support shared by the rover nodes: parameters from ParamSpecs, QoS, input checks, main().

This is the only module of rover_common that imports rclpy; the cores never do.
"""
from __future__ import annotations

import math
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

from rover_common.codec import quaternion_to_yaw, stamp_to_ns
from rover_common.params import ParamError, ParamSpec, resolve

# Every per-step topic: reliable, transient-local so that a subscriber that matches late
# (multi-process discovery) still receives the step it is waiting for, and keep-last 1000
# (90 s of simulated steps) so that a reader outside the lockstep chain (monitor, recorder)
# can fall far behind without losing messages, with bounded memory.
STEP_QOS = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                      history=HistoryPolicy.KEEP_LAST, depth=1000)
# /clock offers transient-local too (volatile subscribers still match), so a recorder that
# matches late gets the ticks it missed.
CLOCK_QOS = QoSProfile(reliability=ReliabilityPolicy.RELIABLE, durability=DurabilityPolicy.TRANSIENT_LOCAL,
                       history=HistoryPolicy.KEEP_LAST, depth=1000)

MAP_FRAME = 'map'
BASE_FRAME = 'base_link'
ABSURD = 1e6  # any |value| above this in a pose/twist/force is rejected as absurd


class BadMessage(ValueError):
    """An incoming message that must be dropped (with a reason)."""


def finite_values(label: str, values: Iterable[float], *, limit: float = ABSURD) -> None:
    for v in values:
        if not math.isfinite(v):
            raise BadMessage(f'{label} has a non-finite value ({v!r})')
        if abs(v) > limit:
            raise BadMessage(f'{label} has an absurd magnitude ({v!r} > {limit:g})')


def checked_yaw(q: Any, label: str) -> float:
    """Yaw of a finite unit quaternion message field; raises BadMessage otherwise."""
    finite_values(label, (q.x, q.y, q.z, q.w))
    if abs(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w - 1.0) > 1e-6:
        raise BadMessage(f'{label} orientation is not a unit quaternion')
    return quaternion_to_yaw(q.x, q.y, q.z, q.w)


def planar_pose(pose: Any, label: str) -> tuple[float, float, float]:
    """(x, y, yaw) of a geometry_msgs/Pose with finite position and unit quaternion."""
    p = pose.position
    finite_values(label, (p.x, p.y))
    return p.x, p.y, checked_yaw(pose.orientation, label)


def header_ns(msg: Any, *, frame_id: str | None, label: str) -> int:
    """Stamp in ns after checking the frame; raises BadMessage."""
    h = msg.header
    if frame_id is not None and h.frame_id != frame_id:
        raise BadMessage(f"{label} has frame_id '{h.frame_id}', expected '{frame_id}'")
    return stamp_to_ns(h.stamp.sec, h.stamp.nanosec)


def _ros_value(v: Any) -> Any:
    return list(v) if isinstance(v, (list, tuple)) else v


class RoverNode(Node):
    """A Node that declares ParamSpecs, validates every set, and rate-limits warnings.

    Subclasses set ``SPECS`` and ``LIVE`` (names that may change while running), and
    implement ``validate(values)`` (build a candidate core, raise on invalid values) and
    ``apply_live(values)``.
    """

    SPECS: Sequence[ParamSpec] = ()
    LIVE: frozenset[str] = frozenset()

    def __init__(self, name: str, **kwargs: Any) -> None:
        super().__init__(name, **kwargs)
        self._warn_last: dict[str, float] = {}
        self.dropped: dict[str, int] = {}
        self.running = False
        for spec in self.SPECS:
            try:
                self.declare_parameter(spec.name, _ros_value(spec.default), ParameterDescriptor(
                    description=f'{spec.description} [{spec.source}]'))
            except ParameterException as exc:  # e.g. an override of the wrong ROS type
                raise ParamError(f'{spec.name}: {exc}') from exc
        self.values = self._read_values()
        self.validate(self.values)  # raises at start-up: the node refuses to start
        self.add_on_set_parameters_callback(self._on_set)

    # -- parameters -------------------------------------------------------------------
    def _read_values(self, changes: Mapping[str, Any] | None = None) -> dict[str, Any]:
        raw = {s.name: self.get_parameter(s.name).value for s in self.SPECS}
        raw.update(changes or {})
        return resolve(self.SPECS, raw)

    def _on_set(self, params: list[Parameter]) -> SetParametersResult:
        changes = {p.name: p.value for p in params if p.name in {s.name for s in self.SPECS}}
        if not changes:
            return SetParametersResult(successful=True)
        if self.running:
            frozen = sorted(set(changes) - self.LIVE)
            if frozen:
                return SetParametersResult(successful=False, reason=(
                    f'{", ".join(frozen)} cannot change while the node is running '
                    f'(live parameters: {", ".join(sorted(self.LIVE)) or "none"}); restart the node'))
        try:
            candidate = self._read_values(changes)
            self.validate(candidate)
        except (ParamError, ValueError) as exc:
            self.get_logger().warning(f'rejected parameter change {changes}: {exc}')
            return SetParametersResult(successful=False, reason=str(exc))
        self.values = candidate
        self.apply_live(candidate)
        return SetParametersResult(successful=True)

    def validate(self, values: Mapping[str, Any]) -> None:  # pragma: no cover - overridden
        raise NotImplementedError

    def apply_live(self, values: Mapping[str, Any]) -> None:
        """Apply accepted live changes (default: nothing is live)."""

    # -- bad input --------------------------------------------------------------------
    def warn_limited(self, key: str, text: str, period_s: float = 2.0) -> None:
        now = time.monotonic()
        if now - self._warn_last.get(key, -math.inf) >= period_s:
            self._warn_last[key] = now
            n = self.dropped.get(key, 0)
            self.get_logger().warning(f'{text} (dropped {n} so far on {key})')

    def drop(self, key: str, reason: str) -> None:
        self.dropped[key] = self.dropped.get(key, 0) + 1
        self.warn_limited(key, f'dropping message on {key}: {reason}')

    def guarded(self, key: str, handler: Callable[[Any], None]) -> Callable[[Any], None]:
        """Wrap a subscription callback: BadMessage/ValueError drop the message, never kill the node."""
        def callback(msg: Any) -> None:
            try:
                handler(msg)
            except BadMessage as exc:
                self.drop(key, str(exc))
            except ValueError as exc:  # a core rejected the values
                self.drop(key, f'rejected by the core: {exc}')
        return callback


def make_executor(context: Any = None) -> Any:
    """EventsExecutor when this rclpy has it (much lower latency), else SingleThreadedExecutor."""
    try:
        from rclpy.experimental import EventsExecutor
        return EventsExecutor(context=context)
    except (ImportError, AttributeError, TypeError):
        return SingleThreadedExecutor(context=context)


def run_node(factory: Callable[[], Node], args: Sequence[str] | None = None) -> int:
    """Standard Jazzy main: init, spin, clean shutdown on Ctrl-C / SIGTERM / external shutdown.

    SIGINT and SIGTERM only set a flag that the spin loop checks (rclpy's own handlers are
    off): a KeyboardInterrupt raised inside a callback that the executor's native loop runs
    surfaces as a pybind11 error or a callback exception with a traceback, not a clean exit.
    """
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
        while rclpy.ok() and not stop:
            executor.spin_until_future_complete(never, timeout_sec=0.5)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        executor.shutdown(timeout_sec=1.0) if hasattr(executor, 'shutdown') else None
        node.destroy_node()
        rclpy.try_shutdown()
    return 0
