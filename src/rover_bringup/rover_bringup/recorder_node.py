"""``record``: rosbag2-compatible MCAP recorder node (``ros2 bag record`` stand-in).

    python -m rover_bringup.recorder_node --output bags/x.mcap --topics /a /b:pkg/msg/T
    python -m rover_bringup.recorder_node -o bags/x.mcap --all [--ros-args ...]

Joins the simulator's start barrier (rover_common.ros.ReadyAnnouncer, node name
``rover_recorder``) once its topics are matched: add it to the simulator's
``start_barrier_nodes`` to record from step 0. Ctrl-C / SIGINT / SIGTERM finalise the file;
after SIGKILL it is readable up to the last
complete chunk (``python -m rover_bringup.bag x.mcap --recover``).
"""

from __future__ import annotations

import argparse
import sys

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.utilities import remove_ros_args

from rover_bringup.bag.recorder import Recorder, RecorderError, RecorderOptions
from rover_bringup.bag.writer import WriterError, WriterOptions
from rover_common.ros import ReadyAnnouncer

PROG = 'record'


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROG, description='Record ROS 2 topics to an MCAP file.')
    p.add_argument('-o', '--output', required=True, help='output .mcap file')
    p.add_argument('--topics', nargs='+', default=[], metavar='TOPIC[:TYPE]',
                   help='topics to record; without a type it is taken from the graph')
    p.add_argument('-a', '--all', action='store_true', help='record every discovered topic')
    p.add_argument('--exclude', nargs='+', default=[], metavar='TOPIC',
                   help='with --all: topics not to record')
    p.add_argument('--include-hidden-topics', action='store_true')
    p.add_argument('--chunk-size', type=int, default=WriterOptions().chunk_size,
                   help='uncompressed chunk size in bytes (default %(default)s)')
    p.add_argument('--flush-interval', type=float, default=1.0,
                   help='close the open chunk after this many seconds (default %(default)s)')
    p.add_argument('--no-compression', action='store_true', help='no zstd chunk compression')
    p.add_argument('--discovery-period', type=float, default=0.25, metavar='S')
    p.add_argument('--overwrite', action='store_true', help='replace an existing output file')
    return p


def main(args: list[str] | None = None) -> int:
    """Record topics to MCAP (command line); the exit code."""
    argv = sys.argv if args is None else ['record', *args]
    parser = _parser()
    opts = parser.parse_args(remove_ros_args(argv)[1:])
    if not opts.topics and not opts.all:
        parser.error('give --topics and/or --all')
    try:
        options = RecorderOptions(
            all_topics=opts.all, include_hidden=opts.include_hidden_topics,
            exclude=tuple(opts.exclude), discovery_period_s=opts.discovery_period,
            writer=WriterOptions(chunk_size=opts.chunk_size, flush_interval_s=opts.flush_interval,
                                 compression='none' if opts.no_compression else 'zstd',
                                 overwrite=opts.overwrite))
    except (RecorderError, WriterError) as exc:
        parser.error(str(exc))

    rclpy.init(args=argv)
    node = rclpy.create_node('rover_recorder')
    try:
        recorder = Recorder(node, opts.output, opts.topics, options=options)
    except (RecorderError, WriterError) as exc:
        print(f'{PROG}: error: {exc}', file=sys.stderr)
        node.destroy_node()
        rclpy.try_shutdown()
        return 1
    # Start barrier: a simulator whose start_barrier_nodes names this node waits for this
    # announcement (every named or discovered topic matched) before step 0.
    ReadyAnnouncer(node, node.get_name(), lambda: not recorder.unmatched())
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        while rclpy.ok():
            executor.spin_once(timeout_sec=0.05)
            recorder.take_pending()  # the rest of what is queued, in one batch
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        recorder.close()
        counts = recorder.counts()
        print(f'{PROG}: wrote {sum(counts.values())} messages on {len(counts)} topics to '
              f'{recorder.path}', file=sys.stderr)
        node.destroy_node()
        rclpy.try_shutdown()
    return 0


if __name__ == '__main__':
    sys.exit(main())
