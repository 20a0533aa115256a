"""``record``: rosbag2-compatible MCAP recorder (``ros2 bag record`` stand-in), ``bag record``.

    record -o bags/x.mcap --topics /a /b:pkg/msg/T     # one .mcap file
    record -o bags/x --all [--ros-args ...]            # a bag directory (x/x_0.mcap + metadata)
    record -o bags/x.mcap --all --log-time stamp       # log time = each message's stamp

Ctrl-C / SIGINT / SIGTERM finalise the bag; after SIGKILL it is readable up to the last
complete chunk (``bag x.mcap --recover``). Exit codes: 0 recorded; 1 a write error (one
line naming the path, the error and the messages lost; what was written is kept and reads
with ``--recover``); 2 bad arguments or the bag could not be created (no file is left).

:func:`main` takes a ``on_started`` hook: a program that needs more from the recorder's node
(one that joins a start barrier, say) calls it with one.
"""

from __future__ import annotations

import argparse
import sys
from typing import Callable

import rclpy
from rclpy.executors import ExternalShutdownException, SingleThreadedExecutor
from rclpy.node import Node
from rclpy.utilities import remove_ros_args

from .recorder import LOG_TIME_POLICIES, Recorder, RecorderError, RecorderOptions
from .writer import WriterError, WriterOptions

PROG = 'record'
NODE_NAME = 'rover_recorder'


def _parser(prog: str = PROG) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=prog, description='Record ROS 2 topics to a bag (MCAP).')
    p.add_argument('-o', '--output', required=True,
                   help='output: x.mcap (one file) or a bag directory (any other name)')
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
    p.add_argument('--overwrite', action='store_true', help='replace an existing output')
    p.add_argument('--log-time', choices=LOG_TIME_POLICIES, default='receive',
                   help="each message's log time: 'receive' (when it reached the recorder, as "
                        "ros2 bag record) or 'stamp' (its header stamp / Clock value, kept "
                        "monotone: a graph's causal order) (default %(default)s)")
    return p


def main(args: list[str] | None = None, *, prog: str = PROG,
         on_started: Callable[[Node, Recorder], None] | None = None) -> int:
    """Record topics to a bag (command line); the exit code.

    ``on_started(node, recorder)`` runs once the recorder is set up, before spinning.
    """
    argv = sys.argv if args is None else [prog, *args]
    parser = _parser(prog)
    opts = parser.parse_args(remove_ros_args(argv)[1:])
    if not opts.topics and not opts.all:
        parser.error('give --topics and/or --all')
    try:
        options = RecorderOptions(
            all_topics=opts.all, include_hidden=opts.include_hidden_topics,
            exclude=tuple(opts.exclude), discovery_period_s=opts.discovery_period,
            log_time=opts.log_time,
            writer=WriterOptions(chunk_size=opts.chunk_size, flush_interval_s=opts.flush_interval,
                                 compression='none' if opts.no_compression else 'zstd',
                                 overwrite=opts.overwrite))
    except (RecorderError, WriterError) as exc:
        parser.error(str(exc))

    rclpy.init(args=argv)
    node = rclpy.create_node(NODE_NAME)
    try:
        recorder = Recorder(node, opts.output, opts.topics, options=options)
    except (RecorderError, WriterError) as exc:
        print(f'{prog}: error: {exc}', file=sys.stderr)
        node.destroy_node()
        rclpy.try_shutdown()
        return 2
    if on_started is not None:
        on_started(node, recorder)
    executor = SingleThreadedExecutor()
    executor.add_node(node)
    try:
        while rclpy.ok():
            try:
                executor.spin_once(timeout_sec=0.05)
            except Exception:  # noqa: BLE001 - a signal shut the context down mid-spin
                if rclpy.ok():
                    raise
                break  # SIGINT/SIGTERM between ok() and the wait: finalise as usual
            recorder.take_pending()  # the rest of what is queued, in one batch
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    finally:
        recorder.close()
        counts = recorder.counts()
        print(f'{prog}: wrote {sum(counts.values())} messages on {len(counts)} topics to '
              f'{recorder.path}', file=sys.stderr)
        node.destroy_node()
        rclpy.try_shutdown()
    if recorder.write_error is not None:
        print(f'{prog}: error: {recorder.write_error}; {recorder.lost_to_write_errors} '
              f'messages lost (the file keeps the rest: read it with --recover)',
              file=sys.stderr)
        return 1
    return 0


if __name__ == '__main__':
    sys.exit(main())
