"""Reader for rosbag2-style MCAP files (pure except :func:`decode`, which imports rclpy lazily).

Two paths:

* normal: needs the MCAP footer and summary (a file closed properly); messages come in
  log-time order through the chunk indexes, chunk CRCs are checked;
* ``recover=True``: ignores the summary and scans the data section record by record --
  a file whose recorder was SIGKILLed is read up to its last complete chunk; a damaged
  chunk is skipped and the scan resumes at the next valid chunk (as ``mcap recover``
  does). Messages come in file order.

Every problem (missing, empty, non-MCAP, truncated, corrupt) is raised as
:class:`BagError` with a one-line message.
"""

from __future__ import annotations

import importlib
import io
import os
import struct
import zlib
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Iterable, Iterator

import yaml
import zstandard
from mcap.data_stream import ReadDataStream
from mcap.exceptions import McapError
from mcap.opcode import Opcode
from mcap.reader import SeekingReader
from mcap.records import Channel, Chunk, Header, Message, Metadata, Schema
from mcap.stream_reader import breakup_chunk

from .qos import QosError, QosProfile, qos_profiles_from_yaml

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

MAGIC = b'\x89MCAP0\r\n'
_FOOTER_RECORD_SIZE = 1 + 8 + 8 + 8 + 4
_RECORD_ERRORS = (McapError, ValueError, struct.error, KeyError, EOFError, OSError,
                  zstandard.ZstdError, IndexError, UnicodeDecodeError, MemoryError, OverflowError)
_KNOWN_OPCODES = frozenset(int(o) for o in Opcode)


class BagError(Exception):
    """A bag cannot be opened, read or decoded. The message is one line."""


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

    def __init__(self, path: str | os.PathLike[str], *, recover: bool = False) -> None:
        self.path = resolve_bag_file(path)  # a bag directory -> its one .mcap file
        self._recover = recover
        self._metadata: list[tuple[str, dict[str, str]]] | None = None
        self._data: bytes | None = None  # whole file, loaded only to resynchronise a scan
        self._file = self._open_file()
        try:
            self._size = os.fstat(self._file.fileno()).st_size
            header = self._check_header()
            if recover or not self._has_footer():
                if not recover:
                    raise BagError(
                        f'{self.path} is truncated or was not closed (no MCAP footer); the '
                        f'recorder was probably killed - open it with recover=True '
                        f'(CLI: --recover) to read it up to its last complete chunk')
                self._info = self._scan_info(header)
            else:
                self._info = self._summary_info(header)
        except BaseException:
            self._file.close()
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
        if self._info.recovered:
            yield from self._scan_messages(wanted, start_ns)
            return
        self._file.seek(0)
        reader = SeekingReader(self._file, validate_crcs=True)
        try:
            for schema, channel, message in reader.iter_messages(
                    topics=None if wanted is None else sorted(wanted), starting_at=start_ns,
                    log_time_order=True):
                yield BagMessage(topic=channel.topic,
                                 type=schema.name if schema is not None else '',
                                 log_time_ns=message.log_time,
                                 publish_time_ns=message.publish_time,
                                 data=bytes(message.data))
        except _RECORD_ERRORS as exc:
            raise BagError(f'{self.path} is corrupt: {_describe(exc)}') from exc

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
            if self._info.recovered:
                self._metadata = [(r.name, dict(r.metadata)) for r in self._scan()
                                  if isinstance(r, Metadata)]
            else:
                self._file.seek(0)
                reader = SeekingReader(self._file, validate_crcs=True)
                try:
                    self._metadata = [(m.name, dict(m.metadata)) for m in reader.iter_metadata()]
                except _RECORD_ERRORS as exc:
                    raise BagError(f'{self.path} is corrupt: {_describe(exc)}') from exc
        return list(self._metadata)

    def close(self) -> None:
        """Close the file."""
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

    def _read_at(self, offset: int, length: int) -> bytes:
        self._file.seek(offset)
        return self._file.read(length)

    def _check_header(self) -> Header:
        if self._size == 0:
            raise BagError(f'{self.path} is empty, not an MCAP file')
        if self._read_at(0, len(MAGIC)) != MAGIC:
            raise BagError(f'{self.path} is not an MCAP file (bad magic bytes)')
        record = self._read_record_at(len(MAGIC))
        if not isinstance(record, Header):
            raise BagError(f'{self.path} is corrupt: no MCAP header record after the magic')
        return record

    def _has_footer(self) -> bool:
        if self._size < 2 * len(MAGIC) + _FOOTER_RECORD_SIZE:
            return False
        tail = self._read_at(self._size - len(MAGIC) - _FOOTER_RECORD_SIZE,
                             _FOOTER_RECORD_SIZE + len(MAGIC))
        return (tail[-len(MAGIC):] == MAGIC and tail[0] == Opcode.FOOTER
                and struct.unpack_from('<Q', tail, 1)[0] == _FOOTER_RECORD_SIZE - 9)

    def _read_record_at(self, offset: int) -> Any:
        """Parse the top-level record at ``offset``; None if incomplete or unparsable."""
        head = self._read_at(offset, 9)
        if len(head) < 9:
            return None
        opcode, length = struct.unpack('<BQ', head)
        if offset + 9 + length > self._size:
            return None
        body = self._file.read(length)
        try:
            return _parse_record(opcode, body)
        except _RECORD_ERRORS:
            return None

    def _summary_info(self, header: Header) -> BagInfo:
        footer_at = self._size - len(MAGIC) - _FOOTER_RECORD_SIZE
        summary_start, _, summary_crc = struct.unpack_from(
            '<QQI', self._read_at(footer_at + 9, 20))
        if summary_start == 0:  # valid MCAP without a summary: fall back to a scan
            return self._scan_info(header)
        if not len(MAGIC) < summary_start <= footer_at:
            raise BagError(f'{self.path} is corrupt: summary offset {summary_start} out of range')
        if summary_crc != 0:
            data = self._read_at(summary_start, footer_at + 9 + 16 - summary_start)
            if zlib.crc32(data) != summary_crc:
                raise BagError(f'{self.path} is corrupt: summary CRC mismatch')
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
        except _RECORD_ERRORS as exc:
            raise BagError(f'{self.path} is corrupt: {_describe(exc)}') from exc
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

    # -- scanning (recovery) --------------------------------------------------------
    def _scan(self) -> Iterator[Schema | Channel | Message | Metadata | str]:
        """Yield data-section records in file order; finally yield a str: why it stopped.

        A damaged record (bad CRC, unparsable, impossible length) is skipped: like
        ``mcap recover``, the scan looks for the next byte offset where a complete chunk
        with a valid CRC starts and reads on from there. The damaged spans are counted in
        the final str (``skipped``). Schemas and channels known only from a damaged chunk
        are taken from the summary section when it is intact (``_summary_records``).
        """
        yield from self._summary_records()
        offset = len(MAGIC)
        skipped: list[tuple[int, int]] = []

        def done(why: str) -> str:
            if not skipped:
                return why
            lost = sum(b - a for a, b in skipped)
            at = ', '.join(str(a) for a, _ in skipped[:5]) + (' ...' if len(skipped) > 5 else '')
            text = f'skipped {len(skipped)} damaged span(s), {lost} bytes, at byte(s) {at}'
            return f'{text}; {why}' if why else text

        while True:
            head = self._read_at(offset, 9)
            if len(head) < 9:
                yield done('end of file without a summary (truncated)')
                return
            opcode, length = struct.unpack('<BQ', head)
            bad: str | None = None
            inner: list[Any] = []
            if offset + 9 + length > self._size:
                bad = f'incomplete record at byte {offset} (truncated)'
            else:
                body = self._file.read(length)
                if opcode in (Opcode.DATA_END, Opcode.FOOTER):
                    yield done('')
                    return
                try:
                    inner = self._records_of(opcode, body)
                except _RECORD_ERRORS as exc:
                    bad = f'corrupt record at byte {offset}: {_describe(exc)}'
            if bad is not None:
                nxt = self._next_chunk(offset + 1)
                if nxt is None:
                    yield done(bad)
                    return
                skipped.append((offset, nxt))
                offset = nxt
                continue
            for record in inner:
                if isinstance(record, (Schema, Channel, Message, Metadata)):
                    yield record
            offset += 9 + length

    def _records_of(self, opcode: int, body: bytes) -> list[Any]:
        if opcode == Opcode.CHUNK:
            chunk = _parse_record(opcode, body)
            if not isinstance(chunk, Chunk):
                raise ValueError('unparsable chunk')
            return list(breakup_chunk(chunk, validate_crc=True))
        if opcode not in _KNOWN_OPCODES:
            raise ValueError(f'unknown opcode 0x{opcode:02x}')
        record = _parse_record(opcode, body)
        return [] if record is None else [record]

    def _next_chunk(self, start: int) -> int | None:
        """Offset of the next complete, CRC-valid chunk record at or after ``start``."""
        if self._data is None:
            self._file.seek(0)
            self._data = self._file.read()
        data = self._data
        pos = start
        while True:
            pos = data.find(bytes([Opcode.CHUNK]), pos)
            if pos < 0 or pos + 9 > len(data):
                return None
            length = struct.unpack_from('<Q', data, pos + 1)[0]
            if pos + 9 + length <= len(data):
                try:
                    self._records_of(Opcode.CHUNK, data[pos + 9:pos + 9 + length])
                    return pos
                except _RECORD_ERRORS:
                    pass
            pos += 1

    def _summary_records(self) -> Iterator[Schema | Channel]:
        """Schemas and channels of an intact summary section (else nothing)."""
        if not self._has_footer():
            return
        try:
            footer_at = self._size - len(MAGIC) - _FOOTER_RECORD_SIZE
            summary_start = struct.unpack_from('<Q', self._read_at(footer_at + 9, 8))[0]
            if not len(MAGIC) < summary_start <= footer_at:
                return
            offset = summary_start
            found: list[Schema | Channel] = []
            while offset < footer_at:
                opcode, length = struct.unpack('<BQ', self._read_at(offset, 9))
                if offset + 9 + length > footer_at:
                    return
                body = self._file.read(length)
                if opcode in (Opcode.SCHEMA, Opcode.CHANNEL):
                    found.append(_parse_record(opcode, body))
                offset += 9 + length
        except _RECORD_ERRORS:
            return
        yield from found

    def _scan_info(self, header: Header) -> BagInfo:
        schemas: dict[int, Schema] = {}
        channels: dict[int, Channel] = {}
        counts: dict[int, int] = {}
        start, end, total = 0, 0, 0
        metadata: Metadata | None = None
        stop = ''
        for record in self._scan():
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

    def _scan_messages(self, wanted: frozenset[str] | None,
                       start_ns: int | None) -> Iterator[BagMessage]:
        schemas: dict[int, Schema] = {}
        channels: dict[int, Channel] = {}
        for record in self._scan():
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


def _parse_record(opcode: int, body: bytes) -> Any:
    """Parse one record body; raises on malformed data; None for unneeded record types."""
    stream = ReadDataStream(io.BytesIO(body))
    if opcode == Opcode.HEADER:
        return Header.read(stream)
    if opcode == Opcode.SCHEMA:
        return Schema.read(stream)
    if opcode == Opcode.CHANNEL:
        return Channel.read(stream)
    if opcode == Opcode.MESSAGE:
        return Message.read(stream, len(body))
    if opcode == Opcode.CHUNK:
        return Chunk.read(stream)
    if opcode == Opcode.METADATA:
        return Metadata.read(stream)
    return None


def _describe(exc: BaseException) -> str:
    text = str(exc).strip().splitlines()
    return f'{type(exc).__name__}: {text[0]}' if text else type(exc).__name__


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
        node = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise BagError(f'{path}: rosbag2 metadata record is not valid YAML') from exc
    return node if isinstance(node, dict) else None


def open_bag(path: str | os.PathLike[str], *, recover: bool = False) -> BagReader:
    """Open a bag file or bag directory for reading."""
    return BagReader(path, recover=recover)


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
                       f'{_describe(exc)}') from exc


# -- rosbag2 bag directories ---------------------------------------------------------------
def read_directory_metadata(directory: str | os.PathLike[str]) -> dict[str, Any] | None:
    """``rosbag2_bagfile_information`` of ``DIR/metadata.yaml``; None if there is no such file."""
    target = Path(directory) / 'metadata.yaml'
    try:
        text = target.read_text(encoding='utf-8')
    except FileNotFoundError:
        return None
    except OSError as exc:
        raise BagError(f'cannot read {target}: {exc.strerror or exc}') from exc
    try:
        node = yaml.safe_load(text)
    except yaml.YAMLError as exc:
        raise BagError(f'{target} is not valid YAML') from exc
    info = node.get('rosbag2_bagfile_information') if isinstance(node, dict) else None
    if not isinstance(info, dict):
        raise BagError(f'{target} has no rosbag2_bagfile_information mapping')
    return info


def resolve_bag_file(path: str | os.PathLike[str]) -> Path:
    """Return the ``.mcap`` file of a bag given as a file or as a rosbag2 bag directory.

    A directory's file is the one ``metadata.yaml`` lists (``relative_file_paths``); without
    ``metadata.yaml`` (a recorder killed before it closed) the directory's only ``.mcap``
    file. Split bags (several files) and non-MCAP storage are refused with the reason.
    """
    p = Path(path)
    if not p.is_dir():
        return p
    meta = read_directory_metadata(p)
    if meta is not None:
        storage = meta.get('storage_identifier', 'mcap')
        if storage != 'mcap':
            raise BagError(f'{p}: storage {storage!r} is not supported (only mcap)')
        files = [str(f) for f in meta.get('relative_file_paths') or []]
        if len(files) != 1:
            raise BagError(f'{p}: metadata.yaml lists {len(files)} storage files; only '
                           f'one-file bags are supported')
        target = p / files[0]
        if not target.is_file():
            raise BagError(f'{p}: metadata.yaml lists {files[0]}, which is missing')
        return target
    found = sorted(f for f in p.iterdir() if f.suffix == '.mcap' and f.is_file())
    if len(found) != 1:
        raise BagError(f'{p} is a directory without metadata.yaml and with {len(found)} '
                       f'.mcap files (need exactly one)')
    return found[0]
