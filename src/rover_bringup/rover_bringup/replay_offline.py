"""Offline replay: feed a recorded run's inputs to ONE node and compare its outputs with the bag.

    python -m rover_bringup.replay_offline BAG --node {ekf_slam,dac_observer,potential_guidance,
        di_controller,range_bearing_sensor} [--params P] [--scenario S] [--set node.param=value ...]
        [--tolerance 0] [--recover] [--timeout 300]

The real node class runs in-process: a fresh rclpy Context initialised with the run's params
file (``--ros-args --params-file``), the node constructed with ``scenario_file`` pointing to
a temporary copy of the run's scenario text; one publisher per input topic publishes the
recorded CDR bytes unchanged (``Publisher.publish(bytes)``) in the order they were
published during the run (publish time, then file order); one subscriber per output topic
collects what the node publishes. Feeding is strictly sequential: each message is published
only after the node's callback has handled the previous one, so the node sees exactly the
recorded order (no inter-topic reordering by the executor, nothing dropped from keep-last
queues); every wait is bounded.

The outputs are then matched with the recorded ones by header stamp and compared field by
field (max abs difference over every numeric field; strings and lengths must match). Only
recorded outputs whose stamp is within the recorded inputs (<= the last stamp of every
input topic) are expected. Exit 0 when every output topic is identical (no missing or extra
message, max |diff| <= ``--tolerance``, default 0), 1 when not, 2 on bad input.

Run context (params/scenario): explicit ``--params``/``--scenario`` > the bag's
``rover_run`` metadata record > the package config; ``--set`` overrides on top (handy to
check that a changed parameter is detected). The replay's DDS traffic is kept inside the
process (``ROS_AUTOMATIC_DISCOVERY_RANGE=OFF`` while its context is created), so it neither
hears nor disturbs a graph running on the same machine.

Determinism notes: SLAM, observer, guidance and controller replays of a lockstep run are
bit-identical. The sensor draws its noise from a seeded generator, so its replay matches only
when the bag holds the run from step 0.

:func:`record_graph_run` is a minimal in-process recorded run (all six nodes and a
:class:`~rover_bringup.bag.Recorder` in one executor) used by the tests.
"""
from __future__ import annotations

import argparse
import math
import os
import sys
import tempfile
import time
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterator, Mapping, Sequence

import yaml

from rover_bringup.bag import BagError, BagReader, get_message_class
from rover_bringup.figures import RUN_METADATA, load_run_context

__all__ = [
    'NODES', 'NodeIO', 'ReplayError', 'ReplayReport', 'TopicComparison', 'main',
    'record_graph_run', 'replay',
]

PROG = 'replay_offline'


@dataclass(frozen=True)
class NodeIO:
    module: str
    cls: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]


NODES: dict[str, NodeIO] = {
    'ekf_slam': NodeIO('rover_slam.slam_node', 'SlamNode',
                       ('/rover/odometry', '/rover/landmark_detections'),
                       ('/slam/pose', '/slam/landmarks')),
    'dac_observer': NodeIO('rover_observer.observer_node', 'ObserverNode',
                           ('/rover/odometry', '/control/thrust'),
                           ('/observer/disturbance', '/observer/rough_terrain')),
    'potential_guidance': NodeIO('rover_guidance.guidance_node', 'GuidanceNode',
                                 ('/slam/pose', '/slam/landmarks', '/observer/disturbance',
                                  '/observer/rough_terrain'),
                                 ('/guidance/setpoint', '/guidance/velocity',
                                  '/guidance/hazards')),
    'di_controller': NodeIO('rover_control.controller_node', 'ControllerNode',
                            ('/slam/pose', '/guidance/setpoint', '/guidance/velocity',
                             '/observer/disturbance', '/rover/odometry'),
                            ('/control/thrust',)),
    'range_bearing_sensor': NodeIO('rover_sim.sensor_node', 'SensorNode',
                                   ('/rover/ground_truth',), ('/rover/landmark_detections',)),
}
SIMULATOR = NodeIO('rover_sim.simulator_node', 'SimulatorNode', ('/control/thrust',),
                   ('/clock', '/rover/ground_truth', '/rover/ground_truth_twist', '/rover/odometry'))

from rover_bringup.recording import GRAPH_TOPICS  # noqa: E402 - one list of the graph's topics
STEP_TOPICS = tuple(t for t in GRAPH_TOPICS if t != '/clock')


class ReplayError(ValueError):
    """The replay cannot be set up (bad bag, missing topics, invalid parameters)."""


# -- report -------------------------------------------------------------------------------
@dataclass
class TopicComparison:
    topic: str
    recorded: int = 0          # recorded messages expected (stamp within the recorded inputs)
    replayed: int = 0          # messages the node published
    compared: int = 0          # stamps present on both sides
    missing: int = 0           # recorded, not reproduced
    extra: int = 0             # reproduced, not recorded
    beyond_inputs: int = 0     # recorded messages stamped after the last recorded input (ignored)
    max_abs_diff: float = 0.0
    worst_field: str | None = None
    worst_stamp_s: float | None = None
    field_max: dict[str, float] = field(default_factory=dict)   # fields whose max diff > 0

    def identical(self, tolerance: float) -> bool:
        return (self.compared > 0 and self.missing == 0 and self.extra == 0
                and self.max_abs_diff <= tolerance)


@dataclass
class ReplayReport:
    bag: Path
    node: str
    context_source: str
    tolerance: float
    inputs: dict[str, int]
    outputs: dict[str, TopicComparison]
    dropped_by_node: dict[str, int]
    stalled: bool
    wall_s: float

    @property
    def identical(self) -> bool:
        return bool(self.outputs) and all(c.identical(self.tolerance) for c in self.outputs.values())

    @property
    def max_abs_diff(self) -> float:
        return max((c.max_abs_diff for c in self.outputs.values()), default=math.inf)

    def format(self) -> str:
        lines = [f'offline replay of {self.node} on {self.bag}',
                 f'  run context: {self.context_source}',
                 '  inputs published: ' + ', '.join(f'{t} {n}' for t, n in self.inputs.items())]
        if self.dropped_by_node:
            lines.append('  dropped by the node: ' + ', '.join(f'{t} {n}' for t, n in self.dropped_by_node.items()))
        if self.stalled:
            lines.append('  note: the node stopped answering for a while (bounded waits expired)')
        width = max(len(t) for t in self.outputs) if self.outputs else 0
        for c in self.outputs.values():
            line = (f'  {c.topic:<{width}}  compared {c.compared:5d}  missing {c.missing:4d}  '
                    f'extra {c.extra:4d}  max |diff| {c.max_abs_diff:.3g}')
            if c.max_abs_diff > 0 and c.worst_field is not None:
                line += f'  (worst: {c.worst_field} at t={c.worst_stamp_s:.2f} s)'
            if c.beyond_inputs:
                line += f'  [{c.beyond_inputs} recorded after the last input, ignored]'
            lines.append(line)
        verdict = 'IDENTICAL' if self.identical else 'DIFFERENT'
        lines.append(f'  result: {verdict} (tolerance {self.tolerance:g}; {self.wall_s:.1f} s wall)')
        return '\n'.join(lines)


# -- message comparison -------------------------------------------------------------------
def _flatten(value: Any, prefix: str, out: dict[str, Any]) -> None:
    if hasattr(value, 'get_fields_and_field_types'):
        for name in value.get_fields_and_field_types():
            _flatten(getattr(value, name), f'{prefix}.{name}' if prefix else name, out)
    elif isinstance(value, (str, bytes, bool, int, float)):
        out[prefix] = value
    else:
        try:
            items = list(value)
        except TypeError:
            out[prefix] = value
            return
        out[f'{prefix}.len'] = len(items)
        for i, item in enumerate(items):
            _flatten(item, f'{prefix}[{i}]', out)


def _diff(a: Any, b: Any) -> float:
    if isinstance(a, (str, bytes)) or isinstance(b, (str, bytes)):
        return 0.0 if a == b else math.inf
    fa, fb = float(a), float(b)
    if math.isnan(fa) or math.isnan(fb):
        return 0.0 if math.isnan(fa) and math.isnan(fb) else math.inf
    if fa == fb:
        return 0.0
    return abs(fa - fb)


def _pattern(key: str) -> str:
    import re
    return re.sub(r'\[\d+\]', '[*]', key)


def compare_messages(recorded: Any, replayed: Any) -> dict[str, float]:
    """Per field (indices generalised to ``[*]``): max abs difference (inf = mismatch)."""
    fa: dict[str, Any] = {}
    fb: dict[str, Any] = {}
    _flatten(recorded, '', fa)
    _flatten(replayed, '', fb)
    out: dict[str, float] = {}
    for key in fa.keys() | fb.keys():
        d = _diff(fa[key], fb[key]) if key in fa and key in fb else math.inf
        pat = _pattern(key)
        out[pat] = max(out.get(pat, 0.0), d)
    return out


def _stamp_ns(msg: Any) -> int:
    return int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)


# -- rclpy plumbing -----------------------------------------------------------------------
@contextmanager
def _discovery_env(isolate: bool) -> Iterator[None]:
    """Keep DDS traffic inside this process while a context and its nodes are created."""
    if not isolate:
        yield
        return
    key = 'ROS_AUTOMATIC_DISCOVERY_RANGE'
    saved = os.environ.get(key)
    os.environ[key] = 'OFF'
    try:
        yield
    finally:
        if saved is None:
            os.environ.pop(key, None)
        else:
            os.environ[key] = saved


def _node_class(io: NodeIO) -> type:
    import importlib
    return getattr(importlib.import_module(io.module), io.cls)


def _typed_params(node: str, over: Mapping[str, Any]) -> list[Any]:
    from rclpy.parameter import Parameter

    from rover_bringup.config import NODE_SPECS
    from rover_common.params import resolve
    typed = resolve(NODE_SPECS[node], dict(over))
    return [Parameter(k, value=typed[k]) for k in over]


def _init_context(params_path: Path) -> Any:
    import rclpy
    from rclpy.context import Context
    from rclpy.signals import SignalHandlerOptions
    ctx = Context()
    rclpy.init(context=ctx, args=['--ros-args', '--params-file', str(params_path)],
               signal_handler_options=SignalHandlerOptions.NO)
    return ctx


def _shutdown(ctx: Any, executor: Any, nodes: Sequence[Any]) -> None:
    import rclpy
    for n in nodes:
        try:
            if executor is not None:
                executor.remove_node(n)
        except Exception:  # noqa: BLE001
            pass
        try:
            n.destroy_node()
        except Exception:  # noqa: BLE001
            pass
    if executor is not None:
        try:
            executor.shutdown(timeout_sec=1.0)
        except Exception:  # noqa: BLE001
            pass
    rclpy.try_shutdown(context=ctx)


def _spin_until(executor: Any, cond: Any, timeout_s: float, step_s: float = 0.01) -> bool:
    deadline = time.monotonic() + timeout_s
    while not cond():
        if time.monotonic() >= deadline:
            return bool(cond())
        executor.spin_once(timeout_sec=step_s)
    return True


# -- replay -------------------------------------------------------------------------------
def _count_takes(node: Any, topics: Sequence[str]) -> dict[str, int]:
    """Count the messages ``node``'s subscriptions on ``topics`` have handled (wraps callbacks)."""
    taken = {t: 0 for t in topics}
    for sub in list(node.subscriptions):
        topic = sub.topic_name
        if topic not in taken:
            continue
        inner = sub.callback

        def wrapped(msg: Any, _inner: Any = inner, _topic: str = topic) -> None:
            try:
                _inner(msg)
            finally:
                taken[_topic] += 1
        sub.callback = wrapped
    seen = {sub.topic_name for sub in node.subscriptions}
    absent = [t for t in topics if t not in seen]
    if absent:
        raise ReplayError(f'{node.get_name()} does not subscribe to {", ".join(absent)}')
    return taken


def _check_topics(reader: BagReader, io: NodeIO, node: str) -> dict[str, str]:
    present = {t.name: t for t in reader.info.topics}
    types = {}
    for topic in (*io.inputs, *io.outputs):
        t = present.get(topic)
        if t is None or t.message_count == 0:
            raise ReplayError(f'{reader.path} has no messages on {topic} ({node} needs it)')
        expected = GRAPH_TOPICS[topic]
        if t.type.replace('/msg/', '/') != expected.replace('/msg/', '/'):
            raise ReplayError(f'{reader.path}: {topic} has type {t.type}, expected {expected}')
        types[topic] = expected
    return types


def replay(bag: str | Path, node: str, *, params: str | Path | None = None,
           scenario: str | Path | None = None, overrides: Mapping[str, Mapping[str, Any]] | None = None,
           tolerance: float = 0.0, recover: bool = False, timeout_s: float = 300.0,
           stall_s: float = 5.0, isolate: bool = True) -> ReplayReport:
    """Replay ``bag``'s inputs of ``node`` through the real node class; compare its outputs.

    Raises :class:`ReplayError` (or :class:`BagError`) when the replay cannot be set up.
    """
    if node not in NODES:
        raise ReplayError(f'unknown node {node!r}; choose one of {", ".join(NODES)}')
    if not (tolerance >= 0.0):
        raise ReplayError(f'tolerance must be >= 0, got {tolerance!r}')
    io = NODES[node]
    bag = Path(bag)
    wall0 = time.monotonic()
    from rclpy.serialization import deserialize_message

    with BagReader(bag, recover=recover) as reader:
        types = _check_topics(reader, io, node)
        ctx_info = load_run_context(reader, params=params, scenario=scenario, overrides=overrides)
        classes = {t: get_message_class(types[t]) for t in types}
        inputs: list[tuple[int, int, str, int, bytes]] = []   # (publish time, order, topic, stamp, data)
        recorded: dict[str, dict[int, list[tuple[bytes, Any]]]] = {t: {} for t in io.outputs}
        try:
            for order, m in enumerate(reader.messages([*io.inputs, *io.outputs])):
                msg = deserialize_message(m.data, classes[m.topic])
                stamp = _stamp_ns(msg)
                if m.topic in io.inputs:
                    inputs.append((m.publish_time_ns, order, m.topic, stamp, m.data))
                if m.topic in recorded:
                    recorded[m.topic].setdefault(stamp, []).append((m.data, msg))
        except BagError:
            raise
        except Exception as exc:  # noqa: BLE001 - undecodable bytes
            raise ReplayError(f'{bag}: cannot decode a recorded message: {exc}') from exc
    inputs.sort(key=lambda r: (r[0], r[1]))
    last_input = {t: max((s for _, _, tt, s, _ in inputs if tt == t), default=-1) for t in io.inputs}
    horizon = min(last_input.values())
    if horizon < 0:
        raise ReplayError(f'{bag} has no input messages for {node}')

    with tempfile.TemporaryDirectory(prefix='rover_replay_') as tmp:
        params_path, scenario_path = ctx_info.write(tmp)
        ctx_info.values()  # FigureError (a ValueError) with a clean message up front
        over = dict(ctx_info.overrides.get(node, {}))
        over['scenario_file'] = str(scenario_path) if scenario_path is not None else ''
        received: dict[str, dict[int, list[tuple[bytes, Any]]]] = {t: {} for t in io.outputs}
        last_output_at = [time.monotonic()]
        counts = {t: 0 for t in io.inputs}
        stalled = False
        nodes: list[Any] = []
        executor = None
        with _discovery_env(isolate):
            ctx = _init_context(params_path)
        try:
            import rclpy
            from rclpy.executors import SingleThreadedExecutor

            from rover_common.ros import STEP_QOS
            with _discovery_env(isolate):
                try:
                    under_test = _node_class(io)(context=ctx, parameter_overrides=_typed_params(node, over))
                except ValueError as exc:
                    raise ReplayError(f'{node} refused the run context: '
                                      f'{ctx_info.relabel(str(exc), tmp)}') from exc
                nodes.append(under_test)
                feeder = rclpy.create_node('offline_replay', context=ctx)
                nodes.append(feeder)
            pubs = {t: feeder.create_publisher(classes[t], t, STEP_QOS) for t in io.inputs}

            def make_cb(topic: str) -> Any:
                def cb(data: bytes) -> None:
                    msg = deserialize_message(data, classes[topic])
                    stamp = _stamp_ns(msg)
                    received[topic].setdefault(stamp, []).append((bytes(data), msg))
                    last_output_at[0] = time.monotonic()
                return cb

            subs = [feeder.create_subscription(classes[t], t, make_cb(t), STEP_QOS, raw=True)
                    for t in io.outputs]
            taken = _count_takes(under_test, io.inputs)
            executor = SingleThreadedExecutor(context=ctx)
            for n in nodes:
                executor.add_node(n)
            matched = _spin_until(executor, lambda: all(p.get_subscription_count() >= 1 for p in pubs.values())
                                  and all(s.get_publisher_count() >= 1 for s in subs), 10.0)
            if not matched:
                raise ReplayError(f'{node} did not connect to the replay publishers within 10 s')
            deadline = wall0 + timeout_s
            for _, _, topic, _, data in inputs:
                pubs[topic].publish(data)
                counts[topic] += 1
                # strictly in recorded order: the node takes this message before the next one
                if not _spin_until(executor, lambda: taken[topic] >= counts[topic],
                                   min(0.2 if stalled else stall_s, max(0.0, deadline - time.monotonic())),
                                   0.005):
                    stalled = True
                if time.monotonic() > deadline:
                    raise ReplayError(f'replay timed out after {timeout_s:g} s')
            expected = {t: {s for s in recorded[t] if s <= horizon} for t in io.outputs}
            last_output_at[0] = time.monotonic()
            _spin_until(executor, lambda: all(expected[t] <= received[t].keys() for t in io.outputs)
                        or time.monotonic() - last_output_at[0] > (0.5 if stalled else stall_s),
                        max(0.0, deadline - time.monotonic()))
            # a short bounded drain: outputs the node might still publish (extra messages)
            last_output_at[0] = time.monotonic()
            _spin_until(executor, lambda: time.monotonic() - last_output_at[0] > 0.1, 1.0)
            dropped = {k: v for k, v in getattr(under_test, 'dropped', {}).items() if v}
        finally:
            _shutdown(ctx, executor, nodes)

    outputs = {t: _compare_topic(t, recorded[t], received[t], horizon) for t in io.outputs}
    return ReplayReport(bag=bag, node=node, context_source=ctx_info.source, tolerance=tolerance,
                        inputs=counts, outputs=outputs, dropped_by_node=dropped, stalled=stalled,
                        wall_s=time.monotonic() - wall0)


def _compare_topic(topic: str, recorded: Mapping[int, list[tuple[bytes, Any]]],
                   replayed: Mapping[int, list[tuple[bytes, Any]]], horizon: int) -> TopicComparison:
    c = TopicComparison(topic=topic)
    c.beyond_inputs = sum(len(v) for s, v in recorded.items() if s > horizon)
    c.replayed = sum(len(v) for v in replayed.values())
    for stamp in sorted(s for s in recorded if s <= horizon):
        rec = recorded[stamp]
        c.recorded += len(rec)
        rep = replayed.get(stamp, [])
        c.missing += max(0, len(rec) - len(rep))
        for (rb, rm), (pb, pm) in zip(rec, rep):
            c.compared += 1
            if rb == pb:
                continue
            for key, d in compare_messages(rm, pm).items():
                if d > 0:
                    c.field_max[key] = max(c.field_max.get(key, 0.0), d)
                if d > c.max_abs_diff:
                    c.max_abs_diff, c.worst_field, c.worst_stamp_s = d, key, stamp * 1e-9
    for stamp, rep in replayed.items():
        n_rec = len(recorded.get(stamp, [])) if stamp <= horizon else 0
        c.extra += max(0, len(rep) - n_rec)
    return c


# -- a minimal recorded run ---------------------------------------------------------------
def record_graph_run(path: str | Path, *, params: str | Path, scenario: str | Path | None,
                     overrides: Mapping[str, Mapping[str, Any]] | None = None,
                     wall_timeout_s: float = 60.0, isolate: bool = True) -> dict[str, Any]:
    """Run the six nodes + a recorder in one executor until the simulator's duration (lockstep).

    The bag gets the ``rover_run`` metadata record (params/scenario text). Returns
    ``{'steps': published steps, 'counts': recorded per topic, 'finished': bool}``.
    """
    from rclpy.executors import SingleThreadedExecutor

    from rover_bringup.bag import Recorder, RecorderOptions, WriterOptions

    ctx_info = load_run_context(None, params=params, scenario=scenario if scenario is not None else '',
                                overrides=overrides)
    meta = {'params_yaml': ctx_info.params_text, 'scenario_yaml': ctx_info.scenario_text or ''}
    if ctx_info.overrides:
        meta['overrides_yaml'] = yaml.safe_dump(ctx_info.overrides)
    names = ('simulator', 'range_bearing_sensor', 'dac_observer', 'ekf_slam', 'potential_guidance',
             'di_controller')
    ios = {'simulator': SIMULATOR, **NODES}
    nodes: list[Any] = []
    executor = None
    recorder = None
    with tempfile.TemporaryDirectory(prefix='rover_record_') as tmp:
        params_path, scenario_path = ctx_info.write(tmp)
        with _discovery_env(isolate):
            ctx = _init_context(params_path)
        try:
            with _discovery_env(isolate):
                built = {}
                for name in names:
                    over = dict(ctx_info.overrides.get(name, {}))
                    over['scenario_file'] = str(scenario_path) if scenario_path else ''
                    if name == 'simulator':
                        over['clock_mode'] = 'lockstep'
                    built[name] = _node_class(ios[name])(context=ctx,
                                                         parameter_overrides=_typed_params(name, over))
                    nodes.append(built[name])
                recorder = Recorder.create(path, dict(GRAPH_TOPICS), context=ctx,
                                           options=RecorderOptions(qos_depth=1000,
                                                                   writer=WriterOptions(overwrite=True)))
                recorder.add_metadata(RUN_METADATA, meta)
            # Not the EventsExecutor: in this rclpy it fails (SystemError) on subscriptions
            # whose callback takes the message info, as the recorder's do.
            executor = SingleThreadedExecutor(context=ctx)
            for n in [*nodes, recorder.node]:
                executor.add_node(n)
            sim = built['simulator']
            finished = _spin_until(executor, lambda: sim.finished, wall_timeout_s, 0.05)
            steps = sim.k
            _spin_until(executor, lambda: all(recorder.counts().get(t, 0) >= steps for t in STEP_TOPICS),
                        5.0, 0.02)
            counts = recorder.counts()
        finally:
            if recorder is not None:
                recorder.close()
            _shutdown(ctx, executor, nodes)
    return {'steps': steps, 'counts': counts, 'finished': finished}


# -- CLI ----------------------------------------------------------------------------------
def main(argv: Sequence[str] | None = None) -> int:
    ap = argparse.ArgumentParser(prog=PROG, description="Replay a recorded run's inputs into one node "
                                 'and compare its outputs with the recorded ones.')
    ap.add_argument('bag', help='recorded run (.mcap)')
    ap.add_argument('--node', required=True, choices=sorted(NODES))
    ap.add_argument('--params', help="params YAML (default: the bag's recorded one, else the package's)")
    ap.add_argument('--scenario', help="scenario YAML (default: the bag's recorded one, else the paper's)")
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE',
                    help='override a parameter of the node under test')
    ap.add_argument('--tolerance', type=float, default=0.0, help='max abs difference accepted (default 0)')
    ap.add_argument('--recover', action='store_true', help='read a bag whose recorder was killed')
    ap.add_argument('--timeout', type=float, default=300.0, help='wall-clock limit of the replay [s]')
    args = ap.parse_args(argv)
    try:
        from rover_bringup.config import parse_overrides
        report = replay(args.bag, args.node, params=args.params, scenario=args.scenario,
                        overrides=parse_overrides(args.set), tolerance=args.tolerance,
                        recover=args.recover, timeout_s=args.timeout)
    except (BagError, ReplayError, ValueError, OSError) as exc:
        print(f'{PROG}: error: {" ".join(str(exc).split()) or type(exc).__name__}', file=sys.stderr)
        return 2
    except KeyboardInterrupt:
        print(f'{PROG}: interrupted', file=sys.stderr)
        return 130
    except Exception as exc:  # noqa: BLE001 - the CLI promises one line, no traceback
        print(f'{PROG}: error: unexpected {type(exc).__name__}: {" ".join(str(exc).split())}',
              file=sys.stderr)
        return 2
    print(report.format())
    return 0 if report.identical else 1


if __name__ == '__main__':
    sys.exit(main())
