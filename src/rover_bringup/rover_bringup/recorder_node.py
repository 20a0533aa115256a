"""``record``: the bag recorder (:mod:`rover_bag.record_cli`) joined to the rover's start barrier.

    python -m rover_bringup.recorder_node --output bags/x.mcap --topics /a /b:pkg/msg/T
    python -m rover_bringup.recorder_node -o bags/x.mcap --all [--ros-args ...]

The options, exit codes and files are those of ``bag record``. Here the recorder also joins
the simulator's start barrier (rover_common.ros.ReadyAnnouncer, node name
``rover_recorder``) once its topics are matched: add it to the simulator's
``start_barrier_nodes`` to record from step 0. After SIGKILL the bag is readable up to the
last complete chunk (``python -m rover_bag x.mcap --recover``).
"""

from __future__ import annotations

import sys

from rclpy.node import Node

from rover_bag.record_cli import main as record_main
from rover_bag.recorder import Recorder
from rover_common.ros import ReadyAnnouncer

PROG = 'record'


def _join_start_barrier(node: Node, recorder: Recorder) -> None:
    # A simulator whose start_barrier_nodes names this node waits for this announcement
    # (every named or discovered topic matched) before step 0.
    ReadyAnnouncer(node, node.get_name(), lambda: not recorder.unmatched())


def main(args: list[str] | None = None) -> int:
    """Record topics to MCAP (command line), announcing readiness; the exit code."""
    return record_main(args, prog=PROG, on_started=_join_start_barrier)


if __name__ == '__main__':
    sys.exit(main())
