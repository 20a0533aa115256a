"""``play``: replay a bag (``ros2 bag play`` stand-in); also ``bag play``.

    play BAG [--rate R] [--loop] [--topics ...] [--start-offset S] [--clock [HZ]]
             [--clock-topic NAME] [--wait-for-subscribers S] [--recover] [--ros-args ...]

BAG is a bag directory (with metadata.yaml, as ``ros2 bag record`` writes) or an .mcap file.
Exit codes: 0 played, 1 the bag could not be read, 2 bad arguments.
"""

from __future__ import annotations

import argparse
import sys

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.utilities import remove_ros_args

from .player import CLOCK_TOPIC, PlayOptions, Player, PlayerError
from .reader import BagError, BagReader

PROG = 'play'


def _parser(prog: str = PROG) -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(
        prog=prog, description='Play back a bag: publish its messages with their recorded '
                               'timing.')
    p.add_argument('bag', help='bag directory (with metadata.yaml) or .mcap file')
    p.add_argument('-r', '--rate', type=float, default=1.0, help='playback rate factor')
    p.add_argument('-l', '--loop', action='store_true', help='play in a loop until Ctrl-C')
    p.add_argument('--topics', nargs='+', default=None, metavar='TOPIC',
                   help='play only these topics')
    p.add_argument('--start-offset', type=float, default=0.0, metavar='S',
                   help='start S seconds into the bag')
    p.add_argument('--clock', type=float, nargs='?', const=40.0, default=0.0, metavar='HZ',
                   help='publish the clock: the recorded clock topic if the bag has it, else '
                        'rosgraph_msgs/Clock synthesised at HZ (default 40)')
    p.add_argument('--clock-topic', default=CLOCK_TOPIC, metavar='NAME',
                   help='the clock topic for --clock (default %(default)s)')
    p.add_argument('--wait-for-subscribers', type=float, default=0.0, metavar='S',
                   help='wait up to S seconds for every topic to have a subscriber')
    p.add_argument('--recover', action='store_true',
                   help='play a bag without summary (killed recorder), in file order')
    return p


def main(args: list[str] | None = None, *, prog: str = PROG) -> int:
    """Play a bag (command line); the exit code."""
    argv = sys.argv if args is None else [prog, *args]
    parser = _parser(prog)
    opts = parser.parse_args(remove_ros_args(argv)[1:])
    try:
        options = PlayOptions(rate=opts.rate, loop=opts.loop,
                              topics=tuple(opts.topics) if opts.topics is not None else None,
                              start_offset_s=opts.start_offset, clock_hz=opts.clock,
                              clock_topic=opts.clock_topic,
                              wait_for_subscribers_s=opts.wait_for_subscribers,
                              recover=opts.recover)
    except PlayerError as exc:
        parser.error(str(exc))
    try:
        reader = BagReader(opts.bag, recover=opts.recover)  # fail fast, before any DDS
    except BagError as exc:
        print(f'{prog}: error: {exc}', file=sys.stderr)
        return 1

    rclpy.init(args=argv)
    node = rclpy.create_node('rover_player')
    player = Player(node, reader, options=options)
    rc = 0
    try:
        stats = player.play()
        print(f'{prog}: published {sum(stats.published.values())} messages in '
              f'{stats.wall_s:.2f} s', file=sys.stderr)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except BagError as exc:
        print(f'{prog}: error: {exc}', file=sys.stderr)
        rc = 1
    finally:
        player.close()
        node.destroy_node()
        rclpy.try_shutdown()
    return rc


if __name__ == '__main__':
    sys.exit(main())
