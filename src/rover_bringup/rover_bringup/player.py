"""``play``: replay a bag; the same command as ``bag play`` (:mod:`rover_bag.play_cli`).

    python -m rover_bringup.player BAG [--rate R] [--loop] [--topics ...] [--clock [HZ]] ...

Kept so that ``python -m rover_bringup.player`` and ``ros2 run rover_bringup play`` go on
working; BAG is a bag directory or an .mcap file.
"""

from __future__ import annotations

import sys

from rover_bag.play_cli import main

__all__ = ['main']

if __name__ == '__main__':
    sys.exit(main())
