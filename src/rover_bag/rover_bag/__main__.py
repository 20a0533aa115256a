"""``bag``: what a bag holds, ``info`` as ``ros2 bag info`` prints it, ``play``, ``record``.

    bag BAG [--recover] [--verify]    a summary; --verify reads and checks every record
    bag info BAG                      what ``ros2 bag info BAG`` (Jazzy) prints
    bag play BAG [...]                replay (``ros2 bag play``; :mod:`rover_bag.play_cli`)
    bag record -o OUT [...]           record (``ros2 bag record``; :mod:`rover_bag.record_cli`)

BAG is a bag directory (with ``metadata.yaml``, as rosbag2 writes it) or a single ``.mcap``
file. Also ``python -m rover_bag``. Exit codes: 0 fine, 1 the bag is unreadable or corrupt
(one line on stderr), 2 bad arguments.
"""

from __future__ import annotations

import argparse
import os
import sys
import time
from pathlib import Path
from typing import Any

from .reader import BagError, BagReader, bag_files, read_directory_metadata
from .strict_yaml import one_line

PROG = 'bag'
_COMMANDS = """commands:
  bag BAG [--recover] [--verify]  what the bag holds (this command)
  bag info BAG                    what `ros2 bag info BAG` prints
  bag play BAG [...]              play it back (bag play --help)
  bag record -o OUT [...]         record topics (bag record --help)"""


def main(argv: list[str] | None = None) -> int:
    """Run ``bag`` (summary, ``info``, ``play``, ``record``); the exit code."""
    argv = sys.argv[1:] if argv is None else list(argv)
    if argv[:1] == ['info']:
        return info_main(argv[1:])
    if argv[:1] == ['play']:
        from .play_cli import main as play_main
        return play_main(argv[1:], prog=f'{PROG} play')
    if argv[:1] == ['record']:
        from .record_cli import main as record_main
        return record_main(argv[1:], prog=f'{PROG} record')
    parser = argparse.ArgumentParser(
        prog=PROG, description='Show what a bag holds (summary, topics, counts).',
        epilog=_COMMANDS, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument('bag', help='bag directory (with metadata.yaml) or .mcap file')
    parser.add_argument('--recover', action='store_true',
                        help='ignore the summary; scan up to the last complete chunk')
    parser.add_argument('--verify', action='store_true',
                        help='also read and check every record: lengths, chunk CRCs and '
                             'sizes, message counts')
    args = parser.parse_args(argv)
    try:
        with BagReader(args.bag, recover=args.recover) as reader:
            info = reader.info
            if args.verify:
                reader.verify()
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


# -- ``info``: the ``ros2 bag info`` text -----------------------------------------------------
_INDENT = ' ' * 19  # rosbag2: the longest field name plus one space


def _format_size(size_b: int) -> str:
    size, units, i = float(size_b), ('B', 'KiB', 'MiB', 'GiB', 'TiB'), 0
    while size >= 1024 and i < 4:
        size /= 1024
        i += 1
    return f'{size:.{0 if i == 0 else 1}f} {units[i]}'


def _format_seconds(ns: int) -> str:
    sec, frac = divmod(int(ns), 1_000_000_000)
    return f'{sec}.{frac:09d}'


def _format_time_point(ns: int) -> str:
    sec, frac = divmod(int(ns), 1_000_000_000)
    local = time.localtime(sec)
    return (f"{time.strftime('%b %e %Y', local)} {time.strftime('%H:%M:%S', local)}.{frac:09d}"
            f' ({_format_seconds(ns)})')


def _lines(first: str, items: list[str]) -> list[str]:
    if not items:
        return [first]
    return [first + items[0]] + [_INDENT + item for item in items[1:]]


def format_ros2_info(meta: dict[str, Any], bag_size_b: int) -> str:
    """Return the text ``ros2 bag info`` prints for a bag's metadata.

    The text ``ros2 bag info`` prints for rosbag2 ``BagMetadata`` ``meta`` (a dict as in
    metadata.yaml). Service event topics are listed apart, as rosbag2 does.
    """
    def is_service(t: dict[str, Any]) -> bool:
        md = t['topic_metadata']
        return md['name'].endswith('/_service_event') and md['type'].endswith('_Event')
    topics = list(meta.get('topics_with_message_count') or [])
    services = [t for t in topics if is_service(t)]
    start = int(meta['starting_time']['nanoseconds_since_epoch'])
    duration = int(meta['duration']['nanoseconds'])
    out = ['']
    out += _lines('Files:             ', [str(f) for f in meta.get('relative_file_paths') or []])
    out.append(f'Bag size:          {_format_size(bag_size_b)}')
    out.append(f"Storage id:        {meta.get('storage_identifier', '')}")
    out.append(f"ROS Distro:        {meta.get('ros_distro') or 'unknown'}")
    out.append(f'Duration:          {_format_seconds(duration)}s')
    out.append(f'Start:             {_format_time_point(start)}')
    out.append(f'End:               {_format_time_point(start + duration)}')
    n_service = sum(int(t['message_count']) for t in services)
    out.append(f"Messages:          {int(meta['message_count']) - n_service}")
    out += _lines('Topic information: ', [
        f"Topic: {t['topic_metadata']['name']} | Type: {t['topic_metadata']['type']} | "
        f"Count: {t['message_count']} | Serialization Format: "
        f"{t['topic_metadata']['serialization_format']}" for t in topics if not is_service(t)])
    out.append(f'Service:           {len(services)}')
    service_lines = [
        f"Service: {t['topic_metadata']['name'][:-len('/_service_event')]} | "
        f"Type: {t['topic_metadata']['type'][:-len('_Event')]} | "
        f"Event Count: {t['message_count']} | Serialization Format: "
        f"{t['topic_metadata']['serialization_format']}" for t in services]
    out.append('Service information: ' + ('\n'.join(
        [service_lines[0]] + [_INDENT + '  ' + s for s in service_lines[1:]])
        if service_lines else ''))
    return '\n'.join(out) + ('\n\n' if services else '\n')  # + print()'s newline


def bag_metadata_of(path: str | os.PathLike[str]) -> tuple[dict[str, Any], int]:
    """Return a bag's rosbag2 metadata and size, found as ``ros2 bag info`` finds them.

    (rosbag2 BagMetadata dict, bag size in bytes) the way ``ros2 bag info`` finds them:
    a directory's ``metadata.yaml`` (size: the files in the directory), else the file.
    """
    p = Path(path)
    if not p.exists():
        raise BagError(f'Bag path {p} does not exist.')
    if p.is_dir():
        meta = read_directory_metadata(p)
        if meta is None:
            raise BagError(f'Could not find metadata in bag directory {p}')
        bag_files(p, meta)  # every listed file inside the bag directory
        size = sum(f.stat().st_size for f in p.iterdir() if f.is_file())
        return meta, size
    with BagReader(p) as reader:
        info = reader.info
    stored = info.rosbag2_metadata or {}
    meta = {
        'storage_identifier': 'mcap', 'relative_file_paths': [str(p)],
        'ros_distro': stored.get('ros_distro', ''),
        'starting_time': {'nanoseconds_since_epoch': info.start_ns},
        'duration': {'nanoseconds': info.duration_ns}, 'message_count': info.message_count,
        'topics_with_message_count': [
            {'topic_metadata': {'name': t.name, 'type': t.type,
                                'serialization_format': t.serialization_format},
             'message_count': t.message_count} for t in info.topics],
    }
    return meta, p.stat().st_size


def info_main(argv: list[str]) -> int:
    """Print a bag's summary as ``ros2 bag info`` does; the exit code."""
    parser = argparse.ArgumentParser(prog=f'{PROG} info',
                                     description='Print what `ros2 bag info PATH` prints.')
    parser.add_argument('bag', help='bag directory (with metadata.yaml) or .mcap file')
    args = parser.parse_args(argv)
    try:
        meta, size = bag_metadata_of(args.bag)
        text = format_ros2_info(meta, size)
    except (BagError, KeyError, TypeError, ValueError, OSError, ArithmeticError) as exc:
        text = str(exc) if isinstance(exc, BagError) else f'{args.bag}: bad metadata: {exc!r}'
        print(f'{parser.prog}: error: {one_line(text)}', file=sys.stderr)
        return 1
    sys.stdout.write(text)
    return 0


if __name__ == '__main__':
    sys.exit(main())
