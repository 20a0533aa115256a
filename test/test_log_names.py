"""Log lines name topics as the user sees them: resolved after namespace and remapping."""
from __future__ import annotations

import time
from typing import Any

import rclpy
from geometry_msgs.msg import TwistStamped
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor


class _Log:
    def __init__(self) -> None:
        self.warnings: list[str] = []

    def warning(self, text: str) -> None:
        self.warnings.append(text)

    def info(self, text: str) -> None:
        pass


def test_a_drop_warning_names_the_remapped_topic_and_counts_under_the_table_name() -> None:
    from rover_observer.observer_node import ObserverNode
    ctx = Context()
    rclpy.init(context=ctx)
    node = ObserverNode(context=ctx, cli_args=['--ros-args', '-r', '__ns:=/robot',
                                               '-r', 'rover/odometry:=/wheel/odom'])
    log = _Log()
    node.get_logger = lambda: log  # type: ignore[method-assign]
    source = rclpy.create_node('driver', context=ctx)
    pub = source.create_publisher(TwistStamped, '/wheel/odom', 10)
    ex = SingleThreadedExecutor(context=ctx)
    for n in (node, source):
        ex.add_node(n)
    try:
        bad = TwistStamped()  # frame_id '' instead of base_link
        deadline = time.monotonic() + 15.0
        while not log.warnings and time.monotonic() < deadline:
            pub.publish(bad)
            ex.spin_once(timeout_sec=0.05)
        assert log.warnings, 'no drop warning within 15 s'
        text: Any = log.warnings[0]
        assert text.startswith('dropping message on /wheel/odom:'), text
        assert 'so far on /wheel/odom)' in text and '/rover/odometry' not in text, text
        assert node.dropped.get('/rover/odometry', 0) >= 1  # the counters keep the table name
    finally:
        ex.shutdown()
        for n in (node, source):
            n.destroy_node()
        rclpy.try_shutdown(context=ctx)
