"""Bad input on every subscriber of every node is dropped and the node keeps working.

The message is dropped (the node's ``dropped`` counter for that topic goes up by exactly one),
the node keeps running (the following good step gives the outputs the core computes without the
bad message), and nothing non-finite is ever published.

One node instance per node type serves all of its cases in turn (each case advances it two
steps); a failed case makes the next one start a fresh node.
"""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Callable, Iterator

import pytest

from support.ros_harness import Driver, NodeCase, node_cases

CASES = node_cases()
PREFIX_STEPS = 3  # good steps 0..2 before the first case


@dataclass(frozen=True)
class Fault:
    name: str
    kind: str                                   # 'value', 'stamp', 'repeat', 'valid'
    mutate: Callable[[Any], None] | None = None
    stamp_back: int = 0                         # 'stamp': stamp of step k - stamp_back
    payload: Any = None                         # 'valid': replaces the payload of step k


def _set(setter: Callable[[Any, float], None], value: float) -> Callable[[Any], None]:
    return lambda msg: setter(msg, value)


def _scale_quaternion(get: Callable[[Any], Any]) -> Callable[[Any], None]:
    def mutate(msg: Any) -> None:
        q = get(msg)
        q.x, q.y, q.z, q.w = 1.5 * q.x, 1.5 * q.y, 1.5 * q.z, 1.5 * q.w
    return mutate


def _frame(msg: Any) -> None:
    msg.header.frame_id = 'odom'


def faults_for(case: NodeCase, topic: str) -> list[Fault]:
    spec = case.inputs[topic]
    fields = list(spec.fields.items())
    first = fields[0][1]
    out = [Fault(f'nan:{path}', 'value', _set(setter, math.nan)) for path, setter in fields]
    out += [Fault('inf', 'value', _set(first, math.inf)),
            Fault('-inf', 'value', _set(fields[-1][1], -math.inf)),
            Fault('absurd', 'value', _set(first, 1e9)),
            Fault('absurd_negative', 'value', _set(fields[-1][1], -1e12)),
            Fault('wrong_frame', 'value', _frame),
            Fault('stale', 'stamp', stamp_back=3), Fault('out_of_order', 'stamp', stamp_back=2),
            Fault('duplicate_of_last', 'stamp', stamp_back=1), Fault('repeated', 'repeat')]
    if case.output_offset:  # the simulator takes only the command of the current step
        out.append(Fault('future', 'stamp', stamp_back=-1))
    if spec.quaternion is not None:
        out.append(Fault('non_unit_quaternion', 'value', _scale_quaternion(spec.quaternion)))
    if spec.array:
        out.append(Fault('empty_array_is_valid', 'valid', payload=[]))
    if topic == '/rover/landmark_detections':
        out.append(Fault('zero_range', 'value',
                         lambda m: (_set(first, 0.0)(m), setattr(m.poses[0].position, 'y', 0.0))))
    if topic == '/observer/rough_terrain':
        out.append(Fault('not_boolean', 'value', _set(first, 0.5)))
    return out


PARAMS = [pytest.param(name, topic, fault, id=f'{name}-{topic}-{fault.name}')
          for name, case in CASES.items() for topic in case.inputs
          for fault in faults_for(case, topic)]


class Pool:
    """At most one node under test alive (they share topic names on one domain)."""

    def __init__(self) -> None:
        self.driver: Driver | None = None
        self.broken = False

    def get(self, name: str) -> Driver:
        if self.driver is not None and (self.broken or self.driver.case.name != name):
            self.close()
        if self.driver is None:
            self.broken = True
            self.driver = Driver(CASES[name])
            for k in range(PREFIX_STEPS):
                self.driver.step(k)
            self.broken = False
        return self.driver

    def close(self) -> None:
        if self.driver is not None:
            d, self.driver = self.driver, None
            d.close()


@pytest.fixture(scope='module')
def pool() -> Iterator[Pool]:
    p = Pool()
    try:
        yield p
    finally:
        p.close()


@pytest.mark.parametrize('name,topic,fault', PARAMS)
def test_bad_input_dropped_node_keeps_working(pool: Pool, name: str, topic: str,
                                              fault: Fault) -> None:
    d = pool.get(name)
    pool.broken = True
    node, k = d.node, d.k
    before = dict(node.dropped)
    sent: list[str] = []
    payloads: dict[str, Any] = {}
    if fault.kind == 'value':
        d.send(k, topic, mutate=fault.mutate)
    elif fault.kind == 'stamp':
        d.send(k, topic, stamp_k=k - fault.stamp_back)
    elif fault.kind == 'repeat':
        d.send(k, topic)
        d.send(k, topic)
        sent.append(topic)
    else:
        payloads[topic] = fault.payload
    if fault.kind != 'valid':
        assert d.h.spin_until(lambda: node.dropped.get(topic, 0) > before.get(topic, 0), 10.0), \
            f'{name} did not drop {fault.name} on {topic} (dropped: {node.dropped})'
    # the following good messages are processed normally: outputs equal the core's
    d.step(k, payloads, skip=sent)
    d.step(k + 1)
    expected = dict(before)
    if fault.kind != 'valid':
        expected[topic] = expected.get(topic, 0) + 1
    assert {t: n for t, n in node.dropped.items() if n} == {t: n for t, n in expected.items() if n}
    d.check_finite()
    pool.broken = False


# -- a far-future stamp must not poison the nodes that keep a "last stamp" ---------------

def test_far_future_stamp_does_not_poison_the_observer_sequencer():
    from rover_common.messages import Odometry, Thrust
    from rover_observer.settings import default_values
    from rover_observer.stepper import ObserverSequencer, ObserverStepper
    seq = ObserverSequencer(ObserverStepper(default_values()))
    step = 90_000_000
    assert len(seq.add_odometry(0, Odometry(0.0, 0.0))) == 1
    with pytest.raises(ValueError, match='absurd'):
        seq.add_odometry(10**15, Odometry(0.0, 0.0))
    seq.add_thrust(0, Thrust(0.1, 0.0))
    out = seq.add_odometry(step, Odometry(0.01, 0.0))
    assert [t for t, _ in out] == [step] and seq.late_steps == 0
