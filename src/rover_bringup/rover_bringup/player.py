"""``play``: replay an MCAP bag (``ros2 bag play`` stand-in).

python -m rover_bringup.player BAG [--rate R] [--loop] [--topics ...]
[--start-offset S] [--clock [HZ]] [--recover] [--ros-args ...]
"""

from __future__ import annotations

import argparse
import sys

import rclpy
from rclpy.executors import ExternalShutdownException
from rclpy.utilities import remove_ros_args

from rover_bringup.bag.player import PlayOptions, Player, PlayerError
from rover_bringup.bag.reader import BagError, BagReader

PROG = 'play'


def _parser() -> argparse.ArgumentParser:
    p = argparse.ArgumentParser(prog=PROG, description='Play back an MCAP bag.')
    p.add_argument('bag', help='.mcap file')
    p.add_argument('-r', '--rate', type=float, default=1.0, help='playback rate factor')
    p.add_argument('-l', '--loop', action='store_true', help='play in a loop until Ctrl-C')
    p.add_argument('--topics', nargs='+', default=None, metavar='TOPIC',
                   help='play only these topics')
    p.add_argument('--start-offset', type=float, default=0.0, metavar='S',
                   help='start S seconds into the bag')
    p.add_argument('--clock', type=float, nargs='?', const=40.0, default=0.0, metavar='HZ',
                   help='publish /clock: the recorded one if present, else synthesised at '
                        'HZ (default 40)')
    p.add_argument('--wait-for-subscribers', type=float, default=0.0, metavar='S',
                   help='wait up to S seconds for every topic to have a subscriber')
    p.add_argument('--recover', action='store_true',
                   help='play a bag without summary (killed recorder), in file order')
    return p


def main(args: list[str] | None = None) -> int:
    """Play a bag (command line); the exit code."""
    argv = sys.argv if args is None else ['play', *args]
    parser = _parser()
    opts = parser.parse_args(remove_ros_args(argv)[1:])
    try:
        options = PlayOptions(rate=opts.rate, loop=opts.loop,
                              topics=tuple(opts.topics) if opts.topics is not None else None,
                              start_offset_s=opts.start_offset, clock_hz=opts.clock,
                              wait_for_subscribers_s=opts.wait_for_subscribers,
                              recover=opts.recover)
    except PlayerError as exc:
        parser.error(str(exc))
    try:
        reader = BagReader(opts.bag, recover=opts.recover)  # fail fast, before any DDS
    except BagError as exc:
        print(f'{PROG}: error: {exc}', file=sys.stderr)
        return 1

    rclpy.init(args=argv)
    node = rclpy.create_node('rover_player')
    player = Player(node, reader, options=options)
    rc = 0
    try:
        stats = player.play()
        print(f'{PROG}: published {sum(stats.published.values())} messages in '
              f'{stats.wall_s:.2f} s', file=sys.stderr)
    except (KeyboardInterrupt, ExternalShutdownException):
        pass
    except BagError as exc:
        print(f'{PROG}: error: {exc}', file=sys.stderr)
        rc = 1
    finally:
        player.close()
        node.destroy_node()
        rclpy.try_shutdown()
    return rc


if __name__ == '__main__':
    sys.exit(main())
