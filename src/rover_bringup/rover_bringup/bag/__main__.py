"""``python -m rover_bringup.bag BAG [--recover]``: print a bag summary (like ``ros2 bag info``)."""

from __future__ import annotations

import argparse
import sys

from .reader import BagError, BagReader


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(prog='python -m rover_bringup.bag',
                                     description='Show what an .mcap bag holds.')
    parser.add_argument('bag', help='.mcap file')
    parser.add_argument('--recover', action='store_true',
                        help='ignore the summary; scan up to the last complete chunk')
    parser.add_argument('--verify', action='store_true',
                        help='also read every message (checks chunk CRCs)')
    args = parser.parse_args(argv)
    try:
        with BagReader(args.bag, recover=args.recover) as reader:
            info = reader.info
            if args.verify:
                read = sum(1 for _ in reader.messages())
                if read != info.message_count:
                    raise BagError(f'{args.bag}: summary says {info.message_count} messages, '
                                   f'read {read}')
    except BagError as exc:
        print(f'{parser.prog}: error: {exc}', file=sys.stderr)
        return 1
    print(f'Files:        {info.path}')
    print(f'Library:      {info.library} (profile {info.profile!r})')
    print(f'Duration:     {info.duration_ns / 1e9:.3f} s')
    print(f'Start/end:    {info.start_ns} / {info.end_ns} ns')
    print(f'Messages:     {info.message_count}')
    if info.recovered:
        print(f'Recovered:    yes ({info.stop_reason or "complete"})')
    print('Topics:')
    for t in info.topics:
        print(f'  {t.name} | {t.type} | {t.message_count} msgs | {t.serialization_format} | '
              f'{t.type_description_hash or "no type hash"}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
