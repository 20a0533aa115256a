"""Foreign endpoints on the graph's topics (pure: no rclpy).

The trust model: ROS 2 without SROS2 lets every participant on a DDS domain publish on any
topic. A run therefore checks its graph for endpoints it did not start:

* a second publisher on a topic the graph owns (``clock``, ``control/thrust``, any step
  topic): every publisher there but the graph table's owner, in the run's namespace, is
  foreign; the same node name twice is reported as such;
* one publisher alone is never foreign, whoever it is: a bag player or a robot's driver may
  stand in for the simulator (replay, "use it with your robot").

rclpy (Jazzy) hands a subscription no publisher identity per message: its message info has
the source and receive timestamps and the sequence numbers, not the sender's gid. So a foreign
message cannot be told from the graph's own: the nodes count the messages that arrive on a
topic while a foreign publisher is on it, and with ``foreign_publishers: refuse`` drop them
all until it has gone (:func:`refusing_readers`). A refused thrust holds the rover (the
simulator and the observer go on with a held command) and the run's last steps can never
complete; in real time the launcher ends a run whose step has waited the stall timeout while
a topic is refused as ``foreign`` (lockstep ends at once anyway).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Iterable, Mapping

from rover_common import graph
from rover_common.params import ParamSpec

FOREIGN_MODES = ('report', 'refuse')
GUARD_SPECS = (
    ParamSpec(name='foreign_publishers', default='report', description=(
        "a second publisher on one of this node's topics: 'report' (count the messages that "
        "arrive while it is there, log it once) or 'refuse' (also drop them); a lockstep run "
        "ends at once either way")),
)
FOREIGN_DEFAULT = str(GUARD_SPECS[0].default)
FOREIGN_CHECK_PERIOD_S = 0.5  # ours: how often a node looks at its topics' publishers


@dataclass(frozen=True)
class Endpoint:
    """A publisher as the ROS graph lists it."""

    node_name: str
    node_namespace: str

    @property
    def fq_name(self) -> str:
        """The node's fully qualified name, '/ns/name'."""
        ns = self.node_namespace.rstrip('/')
        return f'{ns}/{self.node_name}'


def foreign_publishers(key: str, endpoints: Iterable[Endpoint], namespace: str) -> list[str]:
    """Return the foreign publishers of graph topic ``key`` in ``namespace``, described.

    Empty when at most one publisher is there. Otherwise every publisher that is not the
    table's owner of ``key`` in ``namespace`` is named, and an owner's name seen more than
    once is reported as ``'<name> (the same node name twice)'``.
    """
    found = sorted(endpoints, key=lambda e: (e.node_namespace, e.node_name))
    if len(found) <= 1:
        return []
    ns = '/' + namespace.strip('/') if namespace.strip('/') else '/'
    owners = set(graph.publishers_of(key))
    out: list[str] = []
    seen: set[str] = set()
    for e in found:
        own = e.node_name in owners and ('/' + e.node_namespace.strip('/')
                                         if e.node_namespace.strip('/') else '/') == ns
        if not own:
            out.append(e.fq_name)
        elif e.fq_name in seen:
            out.append(f'{e.fq_name} (the same node name twice)')
        seen.add(e.fq_name)
    return sorted(set(out))


def describe(topic: str, foreign: Iterable[str]) -> str:
    """One line naming the topic and the foreign publishers."""
    return f'foreign publisher on {topic}: {", ".join(foreign)}'


def downstream_of(nodes: Iterable[str]) -> set[str]:
    """Return the topic keys that ``nodes`` publish, and those of every node fed by them (closure).

    The graph's loop (controller -> thrust -> simulator -> ...) makes this most of the step
    topics for any node in it; a viewer's outputs feed nothing.
    """
    topics: set[str] = set()
    todo = [n for n in nodes if n in graph.NODES]
    seen: set[str] = set()
    while todo:
        name = todo.pop()
        if name in seen:
            continue
        seen.add(name)
        new = set(graph.NODES[name].outputs) - topics
        topics |= new
        todo += [n.name for n in graph.NODES.values() if new & set(n.inputs)]
    return topics


def refusing_readers(key: str, modes: Mapping[str, str]) -> list[str]:
    """Return the graph's nodes that read topic ``key`` and refuse it (``modes``: node -> mode).

    While a foreign publisher is on ``key``, a node with ``foreign_publishers: refuse`` drops
    every message of it, the graph's own too. The clock is read by every node but its
    publisher (the step clock of ``RoverNode``).
    """
    readers = graph.readers_of(key)
    if key == 'clock':
        readers = [n for n in graph.NODES if n not in graph.publishers_of(key)]
    return sorted(n for n in readers if modes.get(n, FOREIGN_DEFAULT) == 'refuse')
