"""The launcher's recorder: every topic of the rover graph into one rosbag2-compatible MCAP.

GRAPH_TOPICS are the graph table's topics (``rover_common.graph``) under their names in the
default namespace '/'. A rover launched in a namespace (``--namespace /rover1``) is recorded
under its fully qualified names (``/rover1/slam/pose``...): :func:`namespaced`.

Log times follow the graph's causal order (:data:`LOG_TIME`, the bag layer's ``'stamp'``
policy): every graph message carries its step's time t_k, so each one is logged at its
step's sim time (monotone; a late one at the newest time), /clock tick k at t_k too, and a
player at equal log times plays the clock first. rosbag2's convention (receive time on the
recorder's own lagging /clock) is the bag layer's default; docs/recording.md compares them.
"""
from __future__ import annotations

from typing import Any, Collection, Mapping

from rclpy.context import Context

from rover_bag import Recorder, RecorderOptions, WriterOptions
from rover_bringup.markers import VIZ_TOPICS
from rover_common import graph

LOG_TIME = 'stamp'  # the graph recorder's log-time policy (rover_bag.recorder.LOG_TIME_POLICIES)

# Default-namespace name -> type of every recorded topic, from the graph table: the graph's
# own topics (published by its nodes) and the viewers' marker scenes (rover_bringup.markers).
GRAPH_TOPICS = {name: typ for name, typ in graph.topics_of_type().items()
                if graph.publishers_of(graph.topic_by_name(name).key)}
# The simulator's topics (default-namespace names): published once per simulated step.
SIM_TOPICS = tuple(graph.default_name(k) for k in graph.NODES['simulator'].outputs)


def namespaced(topics: dict[str, str], namespace: str = '/') -> dict[str, str]:
    """Topic-table names (default namespace) -> the names the rover uses in ``namespace``."""
    from rover_common.names import resolve_topic
    return {resolve_topic(namespace, t.lstrip('/')): typ for t, typ in topics.items()}


def node_topics(node: str | None, namespace: str = '/') -> set[str]:
    """Return the topics of graph node ``node`` as the rover in ``namespace`` names them."""
    if node not in graph.NODES:
        return set()
    return set(namespaced({graph.default_name(k): '' for k in graph.NODES[node].outputs},
                          namespace))


class GraphRecorder:
    """Wraps the bag layer's Recorder for the launcher (node spun by the launcher's executor)."""

    def __init__(self, *, context: Context, path: str, namespace: str = '/') -> None:
        self.path = str(path)
        self.namespace = namespace
        self.topics = namespaced(GRAPH_TOPICS, namespace)
        wanted = {**self.topics, **namespaced(VIZ_TOPICS, namespace)}
        self.recorder = Recorder.create(self.path, wanted, context=context,
                                        options=RecorderOptions(
                                            qos_depth=1000, wait_for_publishers=True,
                                            discovery_period_s=0.05, log_time=LOG_TIME,
                                            writer=WriterOptions(overwrite=True)))
        self.node = self.recorder.node
        self.closed = False

    def add_run_context(self, **texts: str) -> None:
        """Store the params/scenario text in the bag (figures and offline replay read it)."""
        add = getattr(self.recorder, 'add_metadata', None)
        if add is not None:
            add('rover_run', dict(texts))

    def counts(self) -> dict[str, int]:
        """Messages recorded so far (in the file, not lost to a write error), per topic."""
        return dict(self.recorder.counts())

    @property
    def write_error(self) -> str | None:
        """The first write error (``'cannot write to PATH: reason'``), None while there is none.

        Set when the disk is full or the file cannot be written; the run should then fail.
        """
        return self.recorder.write_error

    @property
    def lost_to_write_errors(self) -> int:
        """Messages the recorder took that are not in the file because of :attr:`write_error`."""
        return self.recorder.lost_to_write_errors

    def close(self) -> None:
        """Finalise the bag (once)."""
        if not self.closed:
            self.closed = True
            self.recorder.close()

    def behind(self, seen: Mapping[str, int], sim_steps: int | None,
               failed: Collection[str] = ()) -> list[str]:
        """Return the recorded topics of which the bag has fewer messages than are known sent.

        Known to be sent: what ``seen`` (an independent subscriber's counts, the monitor's)
        holds, and for the simulator's topics its ``sim_steps`` published steps (None: not
        known). The ``failed`` node's topics are left out: what a killed writer had in
        flight may never come.
        """
        rec = self.counts()
        sim_topics = set(namespaced(dict.fromkeys(SIM_TOPICS, ''), self.namespace))
        out = []
        for t in self.topics:
            want = seen.get(t, 0)
            if sim_steps is not None and t in sim_topics:
                want = max(want, sim_steps)
            if t not in failed and rec.get(t, 0) < want:
                out.append(t)
        return out

    def run_report(self, *, counted: Mapping[str, int], seen: Mapping[str, int],
                   sim_steps: int | None, failed: Collection[str] = ()) -> dict[str, Any]:
        """Return :meth:`report` with what the run knows was published.

        ``counted``: the publish calls of every node (one process; empty when the nodes run
        as processes of their own). Without them a topic was published at least as often as
        any of two independent subscribers (the bag, ``seen``) saw it, and the simulator's
        topics once per step (``sim_steps``).
        """
        published = dict(counted)
        if not published:
            rec = self.counts()
            published = {t: max(rec.get(t, 0), seen.get(t, 0)) for t in self.topics}
            if sim_steps is not None:
                for t in namespaced(dict.fromkeys(SIM_TOPICS, ''), self.namespace):
                    published[t] = max(published[t], sim_steps)
        out = self.report(sim_steps, published, failed=failed)
        out['published_counted'] = bool(counted)
        return out

    def report(self, published_steps: int | None = None,
               published: dict[str, int] | None = None,
               failed: Collection[str] = ()) -> dict[str, Any]:
        """Return the recorded versus published counts per topic.

        ``published`` are counted publish calls (one-process graph); otherwise every topic is
        expected once per simulated step (``published_steps``), marked ``published_inferred``.
        ``failed`` are the topics of a node that died: a killed writer can deliver its last
        message to some readers and not to others, so what the bag misses of them is counted
        apart, as ``lost_from_failed_node``; ``lost`` is what it misses of running nodes
        (including what a write error cost: ``lost_to_write_error`` of them, with
        ``write_error`` its text; the file then reads with ``--recover`` and holds exactly
        ``total_recorded`` messages).
        """
        counts = self.counts()
        per_topic: dict[str, dict[str, Any]] = {t: {'recorded': counts.get(t, 0)}
                                                for t in self.topics}
        for t in per_topic:
            if published is not None and t in published:
                per_topic[t]['published'] = published[t]
            elif published_steps is not None:
                per_topic[t]['published'] = published_steps
                per_topic[t]['published_inferred'] = True
        for t in failed:
            if t in per_topic:
                per_topic[t]['from_failed_node'] = True
        def missing(of_failed: bool) -> int:
            return sum(max(0, v['published'] - v['recorded']) for v in per_topic.values()
                       if 'published' in v and bool(v.get('from_failed_node')) == of_failed)
        known = any('published' in v for v in per_topic.values())
        return {'path': self.path, 'total_recorded': sum(counts.values()), 'topics': per_topic,
                'lost': missing(False) if known else None,
                'lost_from_failed_node': missing(True) if known else None,
                'write_error': self.write_error,
                'lost_to_write_error': self.lost_to_write_errors}


def start_recorder(*, context: Context, path: str, namespace: str = '/') -> GraphRecorder:
    """Return the launcher's recorder of the rover in ``namespace``."""
    return GraphRecorder(context=context, path=path, namespace=namespace)
