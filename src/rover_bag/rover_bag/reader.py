"""Reader for rosbag2-style MCAP files (pure except :func:`decode`, which imports rclpy lazily).

Two paths:

* normal: needs the MCAP footer and summary (a file closed properly); messages come in
  log-time order through the chunk indexes, chunk CRCs are checked;
* ``recover=True``: ignores the summary and scans the data section record by record --
  a file whose recorder was SIGKILLed is read up to its last complete chunk; a damaged
  chunk is skipped and the scan resumes at the next valid chunk (as ``mcap recover``
  does). Messages come in file order.

Chunks are decoded by :mod:`rover_bag.recover` with bounded memory and work (a chunk's
declared size and :data:`~rover_bag.recover.MAX_CHUNK_BYTES` cap its decompression);
:meth:`BagReader.verify` checks every record length, CRC and count. Bag directories'
``metadata.yaml`` is read with :mod:`rover_bag.strict_yaml` and may only name files inside
the directory. Every problem (missing, empty, non-MCAP, truncated, corrupt, hostile) is
raised as :class:`BagError` with a one-line message.
"""

from __future__ import annotations

import heapq
import importlib
import io
import os
from dataclasses import dataclass, field
from pathlib import Path, PurePosixPath
from typing import Any, Iterable, Iterator

from mcap.exceptions import McapError
from mcap.reader import SeekingReader
from mcap.records import Channel, Header, Message, Metadata, Schema
from mcap.summary import Summary

from . import strict_yaml
from .qos import QosError, QosProfile, qos_profiles_from_yaml
from .recover import MAX_CHUNK_BYTES, McapFile, McapFormatError, describe

__all__ = [
    'BagError',
    'BagInfo',
    'BagMessage',
    'BagReader',
    'TopicSummary',
    'decode',
    'get_message_class',
    'open_bag',
]

BAG_METADATA_FILE = 'metadata.yaml'
MAX_METADATA_BYTES = 4 * 1024 * 1024  # metadata.yaml and the rosbag2 record: kilobytes in practice
_SUMMARY_ERRORS = (McapError, McapFormatError, ValueError, KeyError, EOFError, OSError,
                   IndexError, UnicodeDecodeError, MemoryError, OverflowError)


class BagError(Exception):
    """A bag cannot be opened, read or decoded. The message is one line, of bounded length."""

    def __init__(self, message: object) -> None:
        super().__init__(strict_yaml.one_line(message))


@dataclass(frozen=True, kw_only=True)
class BagMessage:
    """One recorded message: topic, type, times, serialized CDR bytes."""

    topic: str
    type: str
    log_time_ns: int
    publish_time_ns: int
    data: bytes = field(repr=False)


@dataclass(frozen=True, kw_only=True)
class TopicSummary:
    """One topic of a bag: name, type, message count, QoS."""

    name: str
    type: str
    serialization_format: str
    message_count: int
    offered_qos_profiles: tuple[QosProfile, ...]
    type_description_hash: str
    schema_encoding: str
    schema_text: str = field(repr=False)


@dataclass(frozen=True, kw_only=True)
class BagInfo:
    """A bag's summary: topics, counts, time span, how it was read."""

    path: Path
    profile: str
    library: str
    message_count: int
    start_ns: int
    end_ns: int
    topics: tuple[TopicSummary, ...]
    recovered: bool
    rosbag2_metadata: dict[str, Any] | None = field(repr=False)
    stop_reason: str = ''  # recovery only: why the scan stopped before a summary

    @property
    def duration_ns(self) -> int:
        """The time span of the bag's messages [ns]."""
        return self.end_ns - self.start_ns

    def topic(self, name: str) -> TopicSummary:
        """Return the summary of topic ``name`` (KeyError when absent)."""
        for t in self.topics:
            if t.name == name:
                return t
        raise BagError(f'topic {name!r} is not in {self.path}')


class BagReader:
    """Open a bag; see module docstring. Use as a context manager or call :meth:`close`."""

    def __init__(self, path: str | os.PathLike[str], *, recover: bool = False,
                 max_chunk_bytes: int = MAX_CHUNK_BYTES) -> None:
        self.path = resolve_bag_file(path)  # a bag directory -> its one .mcap file
        self._metadata: list[tuple[str, dict[str, str]]] | None = None
        self._summary: Summary | None = None
        self._summary_start = 0
        self._file = self._open_file()
        try:
            size = os.fstat(self._file.fileno()).st_size
            self._mcap = McapFile(self._file, size, str(self.path), max_chunk_bytes)
            try:
                header = self._mcap.header()
                has_footer = self._mcap.has_footer()
            except McapFormatError as exc:
                raise BagError(str(exc)) from exc
            if recover or not has_footer:
                if not recover:
                    raise BagError(
                        f'{self.path} is truncated or was not closed (no MCAP footer); the '
                        f'recorder was probably killed - open it with recover=True '
                        f'(CLI: --recover) to read it up to its last complete chunk')
                self._info = self._scan_info(header)
            else:
                self._info = self._summary_info(header)
        except BaseException:
            self.close()
            raise

    # -- public ---------------------------------------------------------------------
    @property
    def info(self) -> BagInfo:
        """The bag's summary."""
        return self._info

    def messages(self, topics: Iterable[str] | None = None, *,
                 start_ns: int | None = None) -> Iterator[BagMessage]:
        """Yield messages (optionally of ``topics`` only, log time >= ``start_ns``)."""
        wanted = None if topics is None else frozenset(topics)
        if self._info.recovered or self._summary is None or not self._summary.chunk_indexes:
            yield from self._scan_messages(wanted, start_ns, recover=self._info.recovered)
            return
        try:
            yield from self._indexed_messages(self._summary, wanted, start_ns)
        except McapFormatError as exc:
            raise BagError(_corrupt(self.path, exc)) from exc

    def verify(self) -> int:
        """Read every record and check every length, CRC and count; returns the messages read.

        Normal path: the data section is walked record by record up to the summary (every
        record length must fit; every chunk is decoded and its CRC checked), each chunk
        index must point at a chunk record of its length, and the messages per channel must
        equal the summary's statistics. Recovered bag: the scan is repeated and must find
        the messages it found on opening. Raises :class:`BagError` on the first problem.
        """
        if self._info.recovered or self._summary is None:
            read = sum(1 for _ in self._scan_messages(None, None,
                                                      recover=self._info.recovered))
            if read != self._info.message_count:
                raise BagError(f'{self.path}: found {self._info.message_count} messages on '
                               f'opening, read {read}')
            return read
        summary = self._summary
        counts: dict[int, int] = {}
        try:
            for record in self._mcap.scan(recover=False, end=self._summary_start):
                if isinstance(record, Message):
                    counts[record.channel_id] = counts.get(record.channel_id, 0) + 1
            for ci in summary.chunk_indexes:
                self._mcap.check_chunk_index(ci.chunk_start_offset, ci.chunk_length)
        except McapFormatError as exc:
            raise BagError(_corrupt(self.path, exc)) from exc
        read = sum(counts.values())
        stats = summary.statistics
        if stats is not None:
            if read != stats.message_count:
                raise BagError(f'{self.path}: summary says {stats.message_count} messages, '
                               f'read {read}')
            for cid, n in stats.channel_message_counts.items():
                if counts.get(cid, 0) != n:
                    raise BagError(f'{self.path}: summary says {n} messages on channel {cid}, '
                                   f'read {counts.get(cid, 0)}')
        return read

    def metadata(self, name: str) -> dict[str, str] | None:
        """Return the last MCAP metadata record called ``name`` (None if there is none)."""
        found: dict[str, str] | None = None
        for record_name, data in self.metadata_records():
            if record_name == name:
                found = data
        return found

    def metadata_records(self) -> list[tuple[str, dict[str, str]]]:
        """Every MCAP metadata record as (name, data), in file order."""
        if self._metadata is None:
            if self._info.recovered or self._summary is None:
                self._metadata = [(r.name, dict(r.metadata))
                                  for r in self._records(recover=self._info.recovered)
                                  if isinstance(r, Metadata)]
            else:
                self._file.seek(0)
                reader = SeekingReader(self._file, validate_crcs=True)
                try:
                    self._metadata = [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]
                except _SUMMARY_ERRORS as exc:
                    raise BagError(f'{self.path} is corrupt: {describe(exc)}') from exc
        return list(self._metadata)

    def close(self) -> None:
        """Close the file."""
        mcap_file = getattr(self, '_mcap', None)
        if mcap_file is not None:
            mcap_file.close()
        self._file.close()

    def __enter__(self) -> BagReader:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # -- opening --------------------------------------------------------------------
    def _open_file(self) -> io.BufferedReader:
        if self.path.is_dir():
            raise BagError(f'{self.path} is a directory, not an .mcap file')
        try:
            return open(self.path, 'rb')
        except OSError as exc:
            raise BagError(f'cannot open {self.path}: {exc.strerror or exc}') from exc

    def _summary_info(self, header: Header) -> BagInfo:
        try:
            summary_start = self._mcap.check_summary()
        except McapFormatError as exc:
            raise BagError(str(exc)) from exc
        if summary_start == 0:  # valid MCAP without a summary: fall back to a scan
            return self._scan_info(header)
        self._file.seek(0)
        reader = SeekingReader(self._file, validate_crcs=True)
        try:
            summary = reader.get_summary()
            if summary is None:
                return self._scan_info(header)
            for ci in summary.chunk_indexes:
                if ci.chunk_start_offset + ci.chunk_length > summary_start:
                    raise BagError(f'{self.path} is corrupt: chunk index points past the data')
            metadata = [m for m in reader.iter_metadata() if m.name == 'rosbag2']
        except _SUMMARY_ERRORS as exc:
            raise BagError(f'{self.path} is corrupt: {describe(exc)}') from exc
        self._summary, self._summary_start = summary, summary_start
        stats = summary.statistics
        counts = dict(stats.channel_message_counts) if stats is not None else {}
        topics = tuple(
            _topic_summary(channel, summary.schemas.get(channel.schema_id),
                           counts.get(channel.id, 0), self.path)
            for channel in sorted(summary.channels.values(), key=lambda c: c.id))
        return BagInfo(
            path=self.path,
            profile=header.profile,
            library=header.library,
            message_count=stats.message_count if stats is not None else sum(counts.values()),
            start_ns=stats.message_start_time if stats is not None else 0,
            end_ns=stats.message_end_time if stats is not None else 0,
            topics=topics,
            recovered=False,
            rosbag2_metadata=_parse_rosbag2_metadata(metadata[-1], self.path)
            if metadata
            else None,
        )

    # -- reading through the chunk indexes ------------------------------------------
    def _indexed_messages(self, summary: Summary, wanted: frozenset[str] | None,
                          start_ns: int | None) -> Iterator[BagMessage]:
        """Messages in log-time order: chunks are decoded when the merge reaches them.

        One heap holds the chunks not yet opened (keyed by their first log time) and the next
        message of each opened chunk (by log time, then file position), so a message is
        yielded only when no chunk that could hold an earlier one is left. A chunk whose
        messages ascend in log time (as recorders write them) is decoded one message at a
        time; another one is decoded whole into the heap (as mcap's own reader does).
        """
        channels = summary.channels
        # (time, kind 0 = chunk / 1 = message, offset, index, payload, rest of the chunk)
        heap: list[tuple[int, int, int, int, Any, Iterator[tuple[int, BagMessage]] | None]] = []
        for ci in summary.chunk_indexes:
            if start_ns is not None and ci.message_end_time < start_ns:
                continue
            if wanted is not None and ci.message_index_offsets and not any(
                    channels[c].topic in wanted for c in ci.message_index_offsets
                    if c in channels):
                continue
            heap.append((ci.message_start_time, 0, ci.chunk_start_offset, -1, ci, None))
        heapq.heapify(heap)

        def wanted_messages(offset: int,
                            records: Iterator[Any]) -> Iterator[tuple[int, BagMessage]]:
            for index, record in enumerate(records):
                if not isinstance(record, Message):
                    continue
                channel = channels.get(record.channel_id)
                if channel is None:
                    raise McapFormatError(f'a message at byte {offset} is on channel '
                                          f'{record.channel_id}, which the summary lacks')
                if wanted is not None and channel.topic not in wanted:
                    continue
                if start_ns is not None and record.log_time < start_ns:
                    continue
                schema = summary.schemas.get(channel.schema_id)
                yield index, BagMessage(topic=channel.topic,
                                        type=schema.name if schema is not None else '',
                                        log_time_ns=record.log_time,
                                        publish_time_ns=record.publish_time, data=record.data)

        def push_next(offset: int, rest: Iterator[tuple[int, BagMessage]]) -> None:
            for index, message in rest:
                heapq.heappush(heap, (message.log_time_ns, 1, offset, index, message, rest))
                return

        while heap:
            _, kind, offset, _, item, rest = heapq.heappop(heap)
            if kind == 1:
                yield item
                if rest is not None:
                    push_next(offset, rest)
                continue
            found, records = self._mcap.open_chunk(offset, item.chunk_length)
            stream = wanted_messages(offset, records)
            if found.sorted:
                push_next(offset, stream)
            else:
                for index, message in stream:
                    heapq.heappush(heap, (message.log_time_ns, 1, offset, index, message, None))

    # -- scanning (recovery, or a file without chunk indexes) -----------------------
    def _records(self, *, recover: bool) -> Iterator[Schema | Channel | Message | Metadata | str]:
        """Yield the data section's records (:meth:`McapFile.scan`); BagError on a problem."""
        try:
            yield from self._mcap.scan(recover=recover,
                                       end=self._summary_start if not recover else None)
        except McapFormatError as exc:
            raise BagError(str(exc)) from exc

    def _scan_info(self, header: Header) -> BagInfo:
        schemas: dict[int, Schema] = {}
        channels: dict[int, Channel] = {}
        counts: dict[int, int] = {}
        start, end, total = 0, 0, 0
        metadata: Metadata | None = None
        stop = ''
        for record in self._records(recover=True):
            if isinstance(record, str):
                stop = record
            elif isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel):
                channels[record.id] = record
            elif isinstance(record, Metadata):
                if record.name == 'rosbag2':
                    metadata = record
            else:
                counts[record.channel_id] = counts.get(record.channel_id, 0) + 1
                start = record.log_time if total == 0 else min(start, record.log_time)
                end = max(end, record.log_time)
                total += 1
        topics = tuple(
            _topic_summary(channel, schemas.get(channel.schema_id), counts.get(channel.id, 0),
                           self.path)
            for channel in sorted(channels.values(), key=lambda c: c.id))
        return BagInfo(
            path=self.path, profile=header.profile, library=header.library,
            message_count=total, start_ns=start, end_ns=end, topics=topics, recovered=True,
            rosbag2_metadata=(_parse_rosbag2_metadata(metadata, self.path)
                              if metadata is not None else None),
            stop_reason=stop)

    def _scan_messages(self, wanted: frozenset[str] | None, start_ns: int | None, *,
                       recover: bool = True) -> Iterator[BagMessage]:
        schemas: dict[int, Schema] = {}
        channels: dict[int, Channel] = {}
        if self._summary is not None:
            schemas.update(self._summary.schemas)
            channels.update(self._summary.channels)
        for record in self._records(recover=recover):
            if isinstance(record, Schema):
                schemas[record.id] = record
            elif isinstance(record, Channel):
                channels[record.id] = record
            elif isinstance(record, Message):
                channel = channels.get(record.channel_id)
                if channel is None:  # its channel record was in a damaged chunk
                    continue
                if wanted is not None and channel.topic not in wanted:
                    continue
                if start_ns is not None and record.log_time < start_ns:
                    continue
                schema = schemas.get(channel.schema_id)
                yield BagMessage(topic=channel.topic, type=schema.name if schema else '',
                                 log_time_ns=record.log_time,
                                 publish_time_ns=record.publish_time, data=bytes(record.data))


def _corrupt(path: Path, exc: McapFormatError) -> str:
    """Return ``PATH is corrupt: WHY``, the path said once (the scanner's error may name it)."""
    text = str(exc)
    return text if text.startswith(f'{path} is corrupt') else f'{path} is corrupt: {text}'


def _topic_summary(channel: Channel, schema: Schema | None, count: int,
                   path: Path) -> TopicSummary:
    try:
        qos = qos_profiles_from_yaml(channel.metadata.get('offered_qos_profiles', ''))
    except QosError as exc:
        raise BagError(f'{path}: topic {channel.topic!r}: {exc}') from exc
    try:
        text = schema.data.decode('utf-8') if schema is not None else ''
    except UnicodeDecodeError as exc:
        raise BagError(f'{path} is corrupt: schema of {channel.topic!r} is not UTF-8') from exc
    return TopicSummary(
        name=channel.topic, type=schema.name if schema is not None else '',
        serialization_format=channel.message_encoding, message_count=count,
        offered_qos_profiles=qos,
        type_description_hash=channel.metadata.get('topic_type_hash', ''),
        schema_encoding=schema.encoding if schema is not None else '',
        schema_text=text)


def _parse_rosbag2_metadata(record: Metadata, path: Path) -> dict[str, Any] | None:
    text = record.metadata.get('serialized_metadata')
    if not text:
        return None
    try:
        node = strict_yaml.load(text, source=f"{path} (rosbag2 metadata record)",
                                max_bytes=MAX_METADATA_BYTES)
    except strict_yaml.StrictYamlError as exc:
        raise BagError(f'{exc}') from exc
    return node if isinstance(node, dict) else None


def open_bag(path: str | os.PathLike[str], *, recover: bool = False,
             max_chunk_bytes: int = MAX_CHUNK_BYTES) -> BagReader:
    """Open a bag file or bag directory for reading."""
    return BagReader(path, recover=recover, max_chunk_bytes=max_chunk_bytes)


def get_message_class(type_name: str) -> type:
    """Python class of ``pkg/msg/Type`` (``rosidl_runtime_py`` is not installed here)."""
    parts = type_name.split('/')
    if len(parts) == 2:
        parts = [parts[0], 'msg', parts[1]]
    if len(parts) != 3 or not all(parts):
        raise BagError(f'message type {type_name!r} is not of the form "pkg/msg/Type"')
    package, kind, name = parts
    try:
        module = importlib.import_module(f'{package}.{kind}')
        cls = getattr(module, name)
    except (ImportError, AttributeError) as exc:
        raise BagError(f'message type {type_name!r} is not installed: {exc}') from exc
    return cls


def decode(message: BagMessage) -> Any:
    """Deserialize with rclpy (offline; no node or context needed)."""
    from rclpy.serialization import deserialize_message

    cls = get_message_class(message.type)
    try:
        return deserialize_message(message.data, cls)
    except Exception as exc:  # rclpy raises plain Exception subclasses from C
        raise BagError(f'cannot decode a {message.type} message on {message.topic!r}: '
                       f'{describe(exc)}') from exc


# -- rosbag2 bag directories ---------------------------------------------------------------
def read_directory_metadata(directory: str | os.PathLike[str]) -> dict[str, Any] | None:
    """``rosbag2_bagfile_information`` of ``DIR/metadata.yaml``; None if there is no such file.

    Read strictly (:mod:`rover_bag.strict_yaml`, at most :data:`MAX_METADATA_BYTES`); the
    files it lists are checked by :func:`bag_files`.
    """
    target = Path(directory) / BAG_METADATA_FILE
    try:
        node = strict_yaml.load_file(target, max_bytes=MAX_METADATA_BYTES)
    except FileNotFoundError:
        return None
    except OSError as exc:
        raise BagError(f'cannot read {target}: {exc.strerror or exc}') from exc
    except strict_yaml.StrictYamlError as exc:
        where = target if exc.line is None else f'{target}:{exc.line}:{exc.column}'
        raise BagError(f'{where}: not valid YAML: {exc.problem}') from exc
    info = node.get('rosbag2_bagfile_information') if isinstance(node, dict) else None
    if not isinstance(info, dict):
        raise BagError(f'{target} has no rosbag2_bagfile_information mapping')
    return info


def bag_files(directory: str | os.PathLike[str], meta: dict[str, Any]) -> list[Path]:
    """Return the storage files ``metadata.yaml`` lists (``relative_file_paths``), checked.

    Each must be a relative path inside the bag directory: an absolute path, a ``..``
    component, or a symbolic link that leads out of the directory is refused, as is an entry
    that is not a string.
    """
    d = Path(directory)
    source = d / BAG_METADATA_FILE
    entries = meta.get('relative_file_paths') or []
    if not isinstance(entries, list):
        raise BagError(f'{source}: relative_file_paths must be a list, got '
                       f'{strict_yaml.brief(entries)}')
    base = d.resolve()
    out = []
    for entry in entries:
        if not isinstance(entry, str) or not entry or '\x00' in entry:
            raise BagError(f'{source}: relative_file_paths entry {strict_yaml.brief(entry)} '
                           f'is not a file name')
        rel = PurePosixPath(entry)
        if rel.is_absolute() or '..' in rel.parts or Path(entry).is_absolute():
            raise BagError(f'{source}: relative_file_paths entry {strict_yaml.brief(entry)} is '
                           f'not inside the bag directory (absolute or with ..)')
        target = d / rel
        if not target.resolve().is_relative_to(base):
            raise BagError(f'{source}: relative_file_paths entry {strict_yaml.brief(entry)} '
                           f'leads out of the bag directory (symbolic link)')
        out.append(target)
    return out


def resolve_bag_file(path: str | os.PathLike[str]) -> Path:
    """Return the ``.mcap`` file of a bag given as a file or as a rosbag2 bag directory.

    A directory's file is the one ``metadata.yaml`` lists (``relative_file_paths``, which
    must stay inside the directory: :func:`bag_files`); without ``metadata.yaml`` (a
    recorder killed before it closed) the directory's only ``.mcap`` file. Split bags
    (several files) and non-MCAP storage are refused with the reason.
    """
    p = Path(path)
    if not p.is_dir():
        return p
    meta = read_directory_metadata(p)
    if meta is not None:
        storage = meta.get('storage_identifier', 'mcap')
        if storage != 'mcap':
            raise BagError(f'{p}: storage {strict_yaml.brief(storage)} is not supported '
                           f'(only mcap)')
        files = bag_files(p, meta)
        if len(files) != 1:
            raise BagError(f'{p}: metadata.yaml lists {len(files)} storage files; only '
                           f'one-file bags are supported')
        if not files[0].is_file():
            raise BagError(f'{p}: metadata.yaml lists {files[0].relative_to(p)}, which is '
                           f'missing')
        return files[0]
    found = sorted(f for f in p.iterdir() if f.suffix == '.mcap' and f.is_file())
    if len(found) != 1:
        raise BagError(f'{p} is a directory without metadata.yaml and with {len(found)} '
                       f'.mcap files (need exactly one)')
    return found[0]
