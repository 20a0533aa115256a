"""Offline replay: feed a recorded run's inputs to ONE node and compare its outputs with the bag.

    python -m rover_bringup.replay_offline BAG
        --node {ekf_slam,dac_observer,potential_guidance,di_controller,range_bearing_sensor}
        [--params P] [--scenario S] [--set node.param=value ...] [--tolerance 0] [--recover]
        [--timeout 300]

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

The report types and the comparison are in :mod:`rover_bringup.replay_report`; the run
context in :mod:`rover_bringup.run_context`.
"""
from __future__ import annotations

import argparse
import os
import sys
import tempfile
import time
from contextlib import contextmanager
from pathlib import Path
from typing import Any, Callable, Iterator, Mapping, Sequence

from rover_bag import BagError, BagReader, get_message_class
from rover_bringup.replay_report import ReplayReport, compare_topic
from rover_bringup.run_context import load_run_context
from rover_common import graph

__all__ = ['NODES', 'ReplayError', 'discovery_env', 'init_context', 'main', 'replay',
           'shutdown', 'spin_until', 'typed_params']

PROG = 'replay_offline'


# The nodes a bag can replay (every graph node but the simulator): inputs and outputs come
# from the graph table, as default-namespace names.
NODES: dict[str, graph.NodeEntry] = {n: e for n, e in graph.NODES.items() if n != 'simulator'}


def inputs_of(entry: graph.NodeEntry) -> tuple[str, ...]:
    """Return the default-namespace names of the node's inputs."""
    return tuple(graph.default_name(k) for k in entry.inputs)


def outputs_of(entry: graph.NodeEntry) -> tuple[str, ...]:
    """Return the default-namespace names of the node's outputs."""
    return tuple(graph.default_name(k) for k in entry.outputs)


class ReplayError(ValueError):
    """The replay cannot be set up (bad bag, missing topics, invalid parameters)."""


# -- rclpy plumbing -----------------------------------------------------------------------
@contextmanager
def discovery_env(isolate: bool) -> Iterator[None]:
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


def typed_params(node: str, over: Mapping[str, Any]) -> list[Any]:
    """Typed rclpy parameter overrides of ``node`` (checked against its specs)."""
    from rclpy.parameter import Parameter

    from rover_bringup.config import NODE_SPECS
    from rover_common.params import resolve
    typed = resolve(NODE_SPECS[node], dict(over))
    return [Parameter(k, value=typed[k]) for k in over]


def init_context(params_path: Path) -> Any:
    """Return a fresh rclpy context initialised with the params file."""
    import rclpy
    from rclpy.context import Context
    from rclpy.signals import SignalHandlerOptions
    ctx = Context()
    rclpy.init(context=ctx, args=['--ros-args', '--params-file', str(params_path)],
               signal_handler_options=SignalHandlerOptions.NO)
    return ctx


def shutdown(ctx: Any, executor: Any, nodes: Sequence[Any]) -> None:
    """Destroy the nodes, shut the executor and the context down (never raises)."""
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


def spin_until(executor: Any, cond: Any, timeout_s: float, step_s: float = 0.01) -> bool:
    """Spin until ``cond()`` or ``timeout_s``; whether it holds."""
    deadline = time.monotonic() + timeout_s
    while not cond():
        if time.monotonic() >= deadline:
            return bool(cond())
        executor.spin_once(timeout_sec=step_s)
    return True


# -- replay -------------------------------------------------------------------------------
def _taken(node: Any, topics: Sequence[str]) -> Callable[[str], int]:
    """``taken(topic)``: how many messages on ``topic`` the node has taken (handled or dropped).

    Read from the node's public ``handled`` and ``dropped`` counters (default-namespace
    names, the replay's). Raises ReplayError when the node does not subscribe to a topic.
    """
    seen = {sub.topic_name for sub in node.subscriptions}
    absent = [t for t in topics if t not in seen]
    if absent:
        raise ReplayError(f'{node.get_name()} does not subscribe to {", ".join(absent)}')
    return lambda topic: node.handled.get(topic, 0) + node.dropped.get(topic, 0)


def _stamp_ns(msg: Any) -> int:
    return int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)


def _check_topics(reader: BagReader, entry: graph.NodeEntry) -> dict[str, str]:
    """Topic -> type of the node's inputs and outputs; ReplayError when the bag lacks one."""
    present = {t.name: t for t in reader.info.topics}
    types = {}
    node = entry.name
    for topic in (*inputs_of(entry), *outputs_of(entry)):
        t = present.get(topic)
        if t is None or t.message_count == 0:
            raise ReplayError(f'{reader.path} has no messages on {topic} ({node} needs it)')
        expected = graph.topic_by_name(topic).type
        if t.type.replace('/msg/', '/') != expected.replace('/msg/', '/'):
            raise ReplayError(f'{reader.path}: {topic} has type {t.type}, expected {expected}')
        types[topic] = expected
    return types


def replay(
    bag: str | Path,
    node: str,
    *,
    params: str | Path | None = None,
    scenario: str | Path | None = None,
    overrides: Mapping[str, Mapping[str, Any]] | None = None,
    tolerance: float = 0.0,
    recover: bool = False,
    timeout_s: float = 300.0,
    stall_s: float = 5.0,
    isolate: bool = True,
) -> ReplayReport:
    """Replay ``bag``'s inputs of ``node`` through the real node class; compare its outputs.

    Raises :class:`ReplayError` (or :class:`BagError`) when the replay cannot be set up.
    """
    if node not in NODES:
        raise ReplayError(f'unknown node {node!r}; choose one of {", ".join(NODES)}')
    if not (tolerance >= 0.0):
        raise ReplayError(f'tolerance must be >= 0, got {tolerance!r}')
    entry = NODES[node]
    ins, outs = inputs_of(entry), outputs_of(entry)
    bag = Path(bag)
    wall0 = time.monotonic()
    from rclpy.serialization import deserialize_message

    with BagReader(bag, recover=recover) as reader:
        types = _check_topics(reader, entry)
        ctx_info = load_run_context(reader, params=params, scenario=scenario, overrides=overrides)
        classes = {t: get_message_class(types[t]) for t in types}
        inputs: list[
            tuple[int, int, str, int, bytes]
        ] = []  # (publish time, order, topic, stamp, data)
        recorded: dict[str, dict[int, list[tuple[bytes, Any]]]] = {t: {} for t in outs}
        try:
            for order, m in enumerate(reader.messages([*ins, *outs])):
                msg = deserialize_message(m.data, classes[m.topic])
                stamp = _stamp_ns(msg)
                if m.topic in ins:
                    inputs.append((m.publish_time_ns, order, m.topic, stamp, m.data))
                if m.topic in recorded:
                    recorded[m.topic].setdefault(stamp, []).append((m.data, msg))
        except BagError:
            raise
        except Exception as exc:  # noqa: BLE001 - undecodable bytes
            raise ReplayError(f'{bag}: cannot decode a recorded message: {exc}') from exc
    inputs.sort(key=lambda r: (r[0], r[1]))
    last_input = {t: max((s for _, _, tt, s, _ in inputs if tt == t), default=-1) for t in ins}
    horizon = min(last_input.values())
    if horizon < 0:
        raise ReplayError(f'{bag} has no input messages for {node}')

    with tempfile.TemporaryDirectory(prefix='rover_replay_') as tmp:
        params_path, scenario_path = ctx_info.write(tmp)
        ctx_info.values()  # RunContextError (a ValueError) with a clean message up front
        over = dict(ctx_info.overrides.get(node, {}))
        over['scenario_file'] = str(scenario_path) if scenario_path is not None else ''
        received: dict[str, dict[int, list[tuple[bytes, Any]]]] = {t: {} for t in outs}
        last_output_at = [time.monotonic()]
        counts = {t: 0 for t in ins}
        stalled = False
        nodes: list[Any] = []
        executor = None
        with discovery_env(isolate):
            ctx = init_context(params_path)
        try:
            import rclpy
            from rclpy.executors import SingleThreadedExecutor

            from rover_common.ros import STEP_QOS
            with discovery_env(isolate):
                try:
                    under_test = entry.node_class()(
                        context=ctx, parameter_overrides=typed_params(node, over)
                    )
                except ValueError as exc:
                    raise ReplayError(
                        f'{node} refused the run context: {ctx_info.relabel(str(exc), tmp)}'
                    ) from exc
                nodes.append(under_test)
                feeder = rclpy.create_node('offline_replay', context=ctx)
                nodes.append(feeder)
            pubs = {t: feeder.create_publisher(classes[t], t, STEP_QOS) for t in ins}

            def make_cb(topic: str) -> Any:
                def cb(data: bytes) -> None:
                    msg = deserialize_message(data, classes[topic])
                    stamp = _stamp_ns(msg)
                    received[topic].setdefault(stamp, []).append((bytes(data), msg))
                    last_output_at[0] = time.monotonic()
                return cb

            subs = [feeder.create_subscription(classes[t], t, make_cb(t), STEP_QOS, raw=True)
                    for t in outs]
            taken = _taken(under_test, ins)
            executor = SingleThreadedExecutor(context=ctx)
            for n in nodes:
                executor.add_node(n)
            matched = spin_until(
                executor,
                lambda: (
                    all(p.get_subscription_count() >= 1 for p in pubs.values())
                    and all(s.get_publisher_count() >= 1 for s in subs)
                ),
                10.0,
            )
            if not matched:
                raise ReplayError(f'{node} did not connect to the replay publishers within 10 s')
            deadline = wall0 + timeout_s
            for _, _, topic, _, data in inputs:
                pubs[topic].publish(data)
                counts[topic] += 1
                # strictly in recorded order: the node takes this message before the next one
                if not spin_until(
                    executor,
                    lambda: taken(topic) >= counts[topic],
                    min(0.2 if stalled else stall_s, max(0.0, deadline - time.monotonic())),
                    0.005,
                ):
                    stalled = True
                if time.monotonic() > deadline:
                    raise ReplayError(f'replay timed out after {timeout_s:g} s')
            expected = {t: {s for s in recorded[t] if s <= horizon} for t in outs}
            last_output_at[0] = time.monotonic()
            spin_until(executor, lambda: all(expected[t] <= received[t].keys() for t in outs)
                        or time.monotonic() - last_output_at[0] > (0.5 if stalled else stall_s),
                        max(0.0, deadline - time.monotonic()))
            # a short bounded drain: outputs the node might still publish (extra messages)
            last_output_at[0] = time.monotonic()
            spin_until(executor, lambda: time.monotonic() - last_output_at[0] > 0.1, 1.0)
            dropped = {k: v for k, v in under_test.dropped.items() if v}
        finally:
            shutdown(ctx, executor, nodes)

    outputs = {t: compare_topic(t, recorded[t], received[t], horizon) for t in outs}
    return ReplayReport(bag=bag, node=node, context_source=ctx_info.source, tolerance=tolerance,
                        inputs=counts, outputs=outputs, dropped_by_node=dropped, stalled=stalled,
                        wall_s=time.monotonic() - wall0)


# -- CLI ----------------------------------------------------------------------------------
def main(argv: Sequence[str] | None = None) -> int:
    """Replay one node of a bag (command line); 0 identical, 1 different, 2 bad input."""
    ap = argparse.ArgumentParser(
        prog=PROG,
        description="Replay a recorded run's inputs into one node "
        'and compare its outputs with the recorded ones.',
    )
    ap.add_argument('bag', help='recorded run (.mcap)')
    ap.add_argument('--node', required=True, choices=sorted(NODES))
    ap.add_argument(
        '--params', help="params YAML (default: the bag's recorded one, else the package's)"
    )
    ap.add_argument(
        '--scenario', help="scenario YAML (default: the bag's recorded one, else the paper's)"
    )
    ap.add_argument('--set', action='append', default=[], metavar='NODE.PARAM=VALUE',
                    help='override a parameter of the node under test')
    ap.add_argument(
        '--tolerance', type=float, default=0.0, help='max abs difference accepted (default 0)'
    )
    ap.add_argument('--recover', action='store_true', help='read a bag whose recorder was killed')
    ap.add_argument(
        '--timeout', type=float, default=300.0, help='wall-clock limit of the replay [s]'
    )
    args = ap.parse_args(argv)
    try:
        from rover_bringup.config import parse_overrides
        report = replay(args.bag, args.node, params=args.params, scenario=args.scenario,
                        overrides=parse_overrides(args.set), tolerance=args.tolerance,
                        recover=args.recover, timeout_s=args.timeout)
    except (BagError, ReplayError, ValueError, OSError) as exc:
        print(
            f'{PROG}: error: {" ".join(str(exc).split()) or type(exc).__name__}', file=sys.stderr
        )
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
