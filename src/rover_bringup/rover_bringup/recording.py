"""The launcher's recorder: every topic of the rover graph into one rosbag2-compatible MCAP."""
from __future__ import annotations

from pathlib import Path
from typing import Any

from rclpy.context import Context

from rover_bringup.bag import Recorder, RecorderOptions, WriterOptions

GRAPH_TOPICS = {
    '/clock': 'rosgraph_msgs/msg/Clock',
    '/rover/ground_truth': 'geometry_msgs/msg/PoseStamped',
    '/rover/ground_truth_twist': 'geometry_msgs/msg/TwistStamped',
    '/rover/odometry': 'geometry_msgs/msg/TwistStamped',
    '/rover/landmark_detections': 'geometry_msgs/msg/PoseArray',
    '/observer/disturbance': 'geometry_msgs/msg/AccelStamped',
    '/observer/rough_terrain': 'geometry_msgs/msg/Vector3Stamped',
    '/slam/pose': 'geometry_msgs/msg/PoseWithCovarianceStamped',
    '/slam/landmarks': 'geometry_msgs/msg/PoseArray',
    '/guidance/setpoint': 'geometry_msgs/msg/PoseStamped',
    '/guidance/velocity': 'geometry_msgs/msg/TwistStamped',
    '/control/thrust': 'geometry_msgs/msg/WrenchStamped',
}


class GraphRecorder:
    """Wraps the bag layer's Recorder for the launcher (node spun by the launcher's executor)."""

    def __init__(self, *, context: Context, path: str) -> None:
        self.path = str(path)
        Path(self.path).parent.mkdir(parents=True, exist_ok=True)
        from rover_bringup.markers import VIZ_TOPICS  # the marker scenes go into the bag too
        self.recorder = Recorder.create(self.path, {**GRAPH_TOPICS, **VIZ_TOPICS}, context=context,
                                        options=RecorderOptions(qos_depth=1000, wait_for_publishers=True,
                                                                discovery_period_s=0.05,
                                                                writer=WriterOptions(overwrite=True)))
        self.node = self.recorder.node
        self.closed = False

    def add_run_context(self, **texts: str) -> None:
        """Store the params/scenario text in the bag (figures and offline replay read it)."""
        add = getattr(self.recorder, 'add_metadata', None)
        if add is not None:
            add('rover_run', dict(texts))

    def counts(self) -> dict[str, int]:
        return dict(self.recorder.counts())

    def close(self) -> None:
        if not self.closed:
            self.closed = True
            self.recorder.close()

    def report(self, published_steps: int | None = None,
               published: dict[str, int] | None = None) -> dict[str, Any]:
        """Recorded versus published counts per topic.

        ``published`` are counted publish calls (one-process graph); otherwise every topic is
        expected once per simulated step (``published_steps``), marked ``published_inferred``.
        """
        counts = self.counts()
        per_topic: dict[str, dict[str, Any]] = {t: {'recorded': counts.get(t, 0)} for t in GRAPH_TOPICS}
        for t in per_topic:
            if published is not None and t in published:
                per_topic[t]['published'] = published[t]
            elif published_steps is not None:
                per_topic[t]['published'] = published_steps
                per_topic[t]['published_inferred'] = True
        known = [v for v in per_topic.values() if 'published' in v]
        return {'path': self.path, 'total_recorded': sum(counts.values()), 'topics': per_topic,
                'lost': sum(max(0, v['published'] - v['recorded']) for v in known) if known else None}


def start_recorder(*, context: Context, path: str) -> GraphRecorder:
    return GraphRecorder(context=context, path=path)
