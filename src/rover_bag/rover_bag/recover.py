"""Record-level MCAP access, bounded: the one module of rover_bag that knows MCAP's internals.

The record layout, the opcodes (``mcap.opcode``) and chunk decompression live here only;
:mod:`rover_bag.reader` reads the summary and metadata through mcap's public
``SeekingReader`` and every chunk through :meth:`McapFile.open_chunk`. What a hostile file
can make this module spend is bounded by the file and by named limits:

* every record length must fit in the file (top-level records) or in its chunk (records
  inside a chunk), and every field must fit in its record;
* a chunk that declares more than :data:`MAX_CHUNK_BYTES` uncompressed is refused before
  anything is decompressed;
* decompression is streamed in steps of at most :data:`DECOMPRESS_STEP_BYTES` and never goes
  past the chunk's declared uncompressed size: a chunk that expands further (a zstd or lz4
  "bomb") is refused as soon as it does;
* the records inside a chunk are parsed as they are decompressed and must be Schema,
  Channel or Message records (the MCAP specification allows no others there): a chunk of
  garbage whose CRC is 0 (no checksum to catch it) is refused at its first bad record, at a
  cost that does not grow with its claimed size;
* a chunk is checked whole in a first pass that keeps no record, then its records are
  decoded one at a time as they are consumed, so memory does not grow with their number
  (a few KiB of zstd can hold millions of tiny valid messages);
* the recovery scan looks for the next valid chunk in a memory map of the file, not a copy.

Recovery (:meth:`McapFile.scan` with ``recover=True``) reads a file without its summary --
a recording whose process was killed -- record by record up to its last complete chunk; a
damaged record is skipped and the scan resumes at the next valid chunk, as ``mcap recover``
does. Every problem is a one-line :class:`McapFormatError`.
"""

from __future__ import annotations

import io
import mmap
import struct
import zlib
from typing import Any, BinaryIO, Callable, Iterator, NamedTuple, Union

import zstandard
from mcap.opcode import Opcode
from mcap.records import Channel, Chunk, Header, Message, Metadata, Schema

try:  # optional, as in mcap itself
    import lz4.frame as _lz4
except ImportError:  # pragma: no cover - lz4 is installed with mcap
    _lz4 = None

__all__ = [
    'DECOMPRESS_STEP_BYTES',
    'MAGIC',
    'MAX_CHUNK_BYTES',
    'McapFile',
    'McapFormatError',
    'Record',
    'ChunkCheck',
    'check_chunk',
    'chunk_records',
    'iter_chunk_records',
    'parse_chunk',
]

MAGIC = b'\x89MCAP0\r\n'
# The largest uncompressed chunk this reader accepts (ours; rosbag2 writes chunks of 768 KiB
# by default, this writer 256 KiB). A chunk declaring more is refused before decompression.
MAX_CHUNK_BYTES = 256 * 1024 * 1024
DECOMPRESS_STEP_BYTES = 1024 * 1024  # decompressed at most this much ahead of the parser
FOOTER_RECORD_SIZE = 1 + 8 + 8 + 8 + 4
_MESSAGE_HEADER = struct.Struct('<HIQQ')  # channel id, sequence, log time, publish time
_KNOWN_OPCODES = frozenset(int(o) for o in Opcode)
_IN_CHUNK = frozenset({Opcode.SCHEMA, Opcode.CHANNEL, Opcode.MESSAGE})

Record = Union[Schema, Channel, Message, Metadata]


class McapFormatError(ValueError):
    """A record is malformed, too large, or fails its CRC. The message is one line."""


# Errors a malformed record can raise from the libraries underneath.
_DECODE_ERRORS = (ValueError, struct.error, EOFError, OSError, zstandard.ZstdError,
                  IndexError, UnicodeDecodeError, MemoryError, OverflowError, RuntimeError)


def describe(exc: BaseException) -> str:
    """Return ``Type: first line`` of an exception (no traceback, one line)."""
    text = str(exc).strip().splitlines()
    if isinstance(exc, McapFormatError):
        return text[0] if text else 'malformed record'
    return f'{type(exc).__name__}: {text[0]}' if text else type(exc).__name__


# -- fields of one record ---------------------------------------------------------------------
class _Fields:
    """Little-endian fields of one record body; reading past its end raises."""

    def __init__(self, body: bytes | memoryview, what: str) -> None:
        self._body = memoryview(body)
        self._pos = 0
        self._what = what

    def take(self, n: int) -> memoryview:
        if n < 0 or self._pos + n > len(self._body):
            raise McapFormatError(f'{self._what} record: a field of {n} bytes at byte '
                                  f'{self._pos} runs past the record ({len(self._body)} bytes)')
        out = self._body[self._pos:self._pos + n]
        self._pos += n
        return out

    def u16(self) -> int:
        return int.from_bytes(self.take(2), 'little')

    def u32(self) -> int:
        return int.from_bytes(self.take(4), 'little')

    def u64(self) -> int:
        return int.from_bytes(self.take(8), 'little')

    def text(self) -> str:
        return str(self.take(self.u32()), 'utf-8')

    def string_map(self) -> dict[str, str]:
        inner = _Fields(self.take(self.u32()), self._what)
        out: dict[str, str] = {}
        while inner.left():
            key = inner.text()
            out[key] = inner.text()
        return out

    def left(self) -> int:
        return len(self._body) - self._pos

    def rest(self) -> bytes:
        return bytes(self.take(self.left()))


def _schema(body: bytes | memoryview) -> Schema:
    f = _Fields(body, 'schema')
    sid, name, encoding = f.u16(), f.text(), f.text()
    return Schema(id=sid, name=name, encoding=encoding, data=bytes(f.take(f.u32())))


def _channel(body: bytes | memoryview) -> Channel:
    f = _Fields(body, 'channel')
    cid, schema_id, topic, encoding = f.u16(), f.u16(), f.text(), f.text()
    return Channel(id=cid, schema_id=schema_id, topic=topic, message_encoding=encoding,
                   metadata=f.string_map())


def _message(body: bytes | memoryview) -> Message:
    if len(body) < _MESSAGE_HEADER.size:
        raise McapFormatError(f'message record of {len(body)} bytes is shorter than its '
                              f'{_MESSAGE_HEADER.size}-byte header')
    channel_id, sequence, log_time, publish_time = _MESSAGE_HEADER.unpack_from(body)
    return Message(channel_id=channel_id, sequence=sequence, log_time=log_time,
                   publish_time=publish_time, data=bytes(body[_MESSAGE_HEADER.size:]))


def _header(body: bytes | memoryview) -> Header:
    f = _Fields(body, 'header')
    return Header(profile=f.text(), library=f.text())


def _metadata(body: bytes | memoryview) -> Metadata:
    f = _Fields(body, 'metadata')
    return Metadata(name=f.text(), metadata=f.string_map())


def parse_chunk(body: bytes | memoryview) -> Chunk:
    """Return the Chunk record of ``body``; its compressed data must fit in the record."""
    f = _Fields(body, 'chunk')
    start, end, size, crc = f.u64(), f.u64(), f.u64(), f.u32()
    compression = f.text()
    data = bytes(f.take(f.u64()))
    return Chunk(message_start_time=start, message_end_time=end, uncompressed_size=size,
                 uncompressed_crc=crc, compression=compression, data=data)


_PARSERS: dict[int, Callable[[Any], Any]] = {
    Opcode.HEADER: _header, Opcode.SCHEMA: _schema, Opcode.CHANNEL: _channel,
    Opcode.MESSAGE: _message, Opcode.CHUNK: parse_chunk, Opcode.METADATA: _metadata,
}


def parse_record(opcode: int, body: bytes | memoryview) -> Any:
    """Parse one top-level record body; None for record types the reader does not need."""
    parser = _PARSERS.get(opcode)
    return None if parser is None else parser(body)


# -- chunks -----------------------------------------------------------------------------------
class _Inflater:
    """A chunk's uncompressed bytes, produced on demand, never past the declared size."""

    def __init__(self, chunk: Chunk, max_bytes: int) -> None:
        self.declared = chunk.uncompressed_size
        if self.declared > max_bytes:
            raise McapFormatError(
                f'chunk declares {self.declared} bytes uncompressed, over the limit of '
                f'{max_bytes} bytes (MAX_CHUNK_BYTES)')
        self.produced = 0
        self.crc = 0
        kind = chunk.compression
        if kind == 'zstd':
            reader = zstandard.ZstdDecompressor().stream_reader(
                io.BytesIO(chunk.data), read_across_frames=True)
            self._read: Callable[[int], bytes] = reader.read
        elif kind == 'lz4':
            if _lz4 is None:  # pragma: no cover
                raise McapFormatError('chunk compression lz4 is not supported (no lz4 module)')
            decompressor = _lz4.LZ4FrameDecompressor()
            pending = [chunk.data]

            def read_lz4(n: int) -> bytes:
                if decompressor.eof:
                    return b''
                data, pending[:] = (pending[0] if pending else b''), []
                return decompressor.decompress(data, max_length=n)
            self._read = read_lz4
        elif kind == '':
            raw = io.BytesIO(chunk.data)
            self._read = raw.read
        else:
            raise McapFormatError(f'unsupported chunk compression {kind[:40]!r}')

    def read(self, n: int) -> bytes:
        """Return the next ``n`` bytes (n <= what is left of the declared size)."""
        parts: list[bytes] = []
        need = n
        while need > 0:
            piece = self._read(need)
            if not piece:
                raise McapFormatError(
                    f'chunk data ends after {self.produced} of the {self.declared} '
                    f'uncompressed bytes it declares')
            self.crc = zlib.crc32(piece, self.crc)
            self.produced += len(piece)
            need -= len(piece)
            parts.append(piece)
        return parts[0] if len(parts) == 1 else b''.join(parts)

    def check_end(self) -> None:
        """Raise if the data expands past the declared size (reads at most one byte more)."""
        if self._read(1):
            raise McapFormatError(
                f'chunk data expands past the {self.declared} uncompressed bytes it declares')


def _walk(chunk: Chunk, max_bytes: int,
          validate_crc: bool = True) -> Iterator[tuple[int, memoryview]]:
    """Yield ``(opcode, body)`` of each record in a chunk as it is decompressed.

    Decompression runs at most :data:`DECOMPRESS_STEP_BYTES` ahead of the parser, so a bad
    record stops the work at once; each must be a Schema, Channel or Message record that
    fits in the declared size. At the end the data must stop exactly at the declared size
    and, when the chunk has a CRC (not 0), match it. Memory: one step plus one record.
    """
    inflater = _Inflater(chunk, max_bytes)
    declared = inflater.declared
    buf = b''
    pos = 0  # read position in buf

    def need(n: int) -> None:
        nonlocal buf, pos
        have = len(buf) - pos
        if have >= n:
            return
        left = declared - inflater.produced
        more = max(n - have, min(DECOMPRESS_STEP_BYTES, left))
        buf = buf[pos:] + inflater.read(min(more, left))
        pos = 0

    consumed = 0  # uncompressed bytes parsed
    while consumed < declared:
        at = consumed
        if declared - consumed < 9:
            raise McapFormatError(f'chunk: {declared - consumed} stray bytes at byte {at} '
                                  f'of its data, too few for a record')
        need(9)
        opcode, length = struct.unpack_from('<BQ', buf, pos)
        pos += 9
        if opcode not in _IN_CHUNK:
            raise McapFormatError(f'chunk: record with opcode 0x{opcode:02x} at byte {at} of '
                                  f'its data (a chunk holds only schema, channel and message '
                                  f'records)')
        if length > declared - consumed - 9:
            raise McapFormatError(f'chunk: record of {length} bytes at byte {at} of its data '
                                  f'runs past its {declared} bytes')
        need(length)
        yield opcode, memoryview(buf)[pos:pos + length]
        pos += length
        consumed += 9 + length
    inflater.check_end()
    if validate_crc and chunk.uncompressed_crc != 0 and inflater.crc != chunk.uncompressed_crc:
        raise McapFormatError(f'chunk CRC mismatch (stored {chunk.uncompressed_crc:#010x}, '
                              f'computed {inflater.crc:#010x})')


class ChunkCheck(NamedTuple):
    """What checking a chunk found: its message count and whether their log times ascend."""

    messages: int
    sorted: bool


def check_chunk(chunk: Chunk, *, max_bytes: int = MAX_CHUNK_BYTES) -> ChunkCheck:
    """Check a whole chunk (every record, its size, its CRC) without keeping any record.

    The first pass of reading a chunk: its records are then produced lazily, one at a time,
    by :func:`iter_chunk_records`, so memory does not grow with their number.
    """
    count, last, ascending = 0, -1, True
    for opcode, body in _walk(chunk, max_bytes):
        if opcode == Opcode.MESSAGE:
            if len(body) < _MESSAGE_HEADER.size:
                _message(body)  # raises, saying why
            log_time = int.from_bytes(body[6:14], 'little')
            ascending = ascending and log_time >= last
            last = log_time
            count += 1
        else:
            _PARSERS[opcode](body)  # schemas and channels: few; parsed to check them
    return ChunkCheck(messages=count, sorted=ascending)


def iter_chunk_records(chunk: Chunk, *, max_bytes: int = MAX_CHUNK_BYTES,
                       validate_crc: bool = True) -> Iterator[Schema | Channel | Message]:
    """Yield the records of a chunk one at a time (after :func:`check_chunk` found it sound).

    Without that check first, records before a problem are yielded before it raises.
    """
    for opcode, body in _walk(chunk, max_bytes, validate_crc):
        yield _PARSERS[opcode](body)


def chunk_records(chunk: Chunk, *, validate_crc: bool = True,
                  max_bytes: int = MAX_CHUNK_BYTES) -> list[Schema | Channel | Message]:
    """Return the records of a chunk (checked whole first: nothing of a bad chunk is kept)."""
    if validate_crc:
        check_chunk(chunk, max_bytes=max_bytes)
    return list(iter_chunk_records(chunk, max_bytes=max_bytes, validate_crc=validate_crc))


_CHUNK_FIXED = struct.Struct('<QQQII')  # start, end, uncompressed size, CRC, compression length
_COMPRESSIONS = (b'', b'zstd', b'lz4')


def _plausible_chunk(data: Any, at: int, length: int) -> bool:
    """Cheap test of a chunk body's fixed fields in place (before copying it to parse it)."""
    if length < _CHUNK_FIXED.size + 8:
        return False
    start, end, _, _, n = _CHUNK_FIXED.unpack_from(data, at)
    if start > end or n > 4 or _CHUNK_FIXED.size + n + 8 > length:
        return False
    at_data = at + _CHUNK_FIXED.size + n
    if data[at + _CHUNK_FIXED.size:at_data] not in _COMPRESSIONS:
        return False
    return struct.unpack_from('<Q', data, at_data)[0] <= length - _CHUNK_FIXED.size - n - 8


# -- a whole file -----------------------------------------------------------------------------
class McapFile:
    """A seekable MCAP file read record by record; nothing is loaded whole."""

    def __init__(self, file: BinaryIO, size: int, name: str,
                 max_chunk_bytes: int = MAX_CHUNK_BYTES) -> None:
        self._file = file
        self.size = size
        self.name = name
        self.max_chunk_bytes = max_chunk_bytes
        self._map: mmap.mmap | None = None

    def close(self) -> None:
        """Release the memory map (the file itself belongs to the caller)."""
        if self._map is not None:
            self._map.close()
            self._map = None

    def read_at(self, offset: int, length: int) -> bytes:
        """Return up to ``length`` bytes at ``offset``."""
        self._file.seek(offset)
        return self._file.read(length)

    # -- header, footer, summary ---------------------------------------------------------
    def header(self) -> Header:
        """Return the header record after the magic; McapFormatError if there is none."""
        if self.size == 0:
            raise McapFormatError(f'{self.name} is empty, not an MCAP file')
        if self.read_at(0, len(MAGIC)) != MAGIC:
            raise McapFormatError(f'{self.name} is not an MCAP file (bad magic bytes)')
        head = self.read_at(len(MAGIC), 9)
        if len(head) == 9 and head[0] == Opcode.HEADER:
            length = struct.unpack_from('<Q', head, 1)[0]
            if len(MAGIC) + 9 + length <= self.size:
                try:
                    return _header(self._file.read(length))
                except _DECODE_ERRORS:
                    pass
        raise McapFormatError(f'{self.name} is corrupt: no MCAP header record after the magic')

    def has_footer(self) -> bool:
        """Return True when the file ends with a footer record and the closing magic."""
        if self.size < 2 * len(MAGIC) + FOOTER_RECORD_SIZE:
            return False
        tail = self.read_at(self.size - len(MAGIC) - FOOTER_RECORD_SIZE,
                            FOOTER_RECORD_SIZE + len(MAGIC))
        return (tail[-len(MAGIC):] == MAGIC and tail[0] == Opcode.FOOTER
                and struct.unpack_from('<Q', tail, 1)[0] == FOOTER_RECORD_SIZE - 9)

    def footer(self) -> tuple[int, int]:
        """Return the footer's ``(summary_start, summary_crc)`` (after :meth:`has_footer`)."""
        at = self.size - len(MAGIC) - FOOTER_RECORD_SIZE
        start, _, crc = struct.unpack_from('<QQI', self.read_at(at + 9, 20))
        return start, crc

    def check_summary(self) -> int:
        """Return the summary's start offset (0: none) after checking its range and CRC."""
        start, crc = self.footer()
        if start == 0:
            return 0
        footer_at = self.size - len(MAGIC) - FOOTER_RECORD_SIZE
        if not len(MAGIC) < start <= footer_at:
            raise McapFormatError(f'{self.name} is corrupt: summary offset {start} out of range')
        if crc != 0:
            computed = 0
            self._file.seek(start)
            left = footer_at + 9 + 16 - start  # the summary, then the footer up to its CRC
            while left > 0:
                piece = self._file.read(min(left, DECOMPRESS_STEP_BYTES))
                if not piece:
                    break
                computed = zlib.crc32(piece, computed)
                left -= len(piece)
            if computed != crc:
                raise McapFormatError(f'{self.name} is corrupt: summary CRC mismatch')
        return start

    def summary_records(self) -> list[Schema | Channel]:
        """Schemas and channels of an intact summary section (else none)."""
        if not self.has_footer():
            return []
        try:
            start = self.footer()[0]
            footer_at = self.size - len(MAGIC) - FOOTER_RECORD_SIZE
            if not len(MAGIC) < start <= footer_at:
                return []
            offset = start
            found: list[Schema | Channel] = []
            while offset < footer_at:
                opcode, length = struct.unpack('<BQ', self.read_at(offset, 9))
                if offset + 9 + length > footer_at:
                    return []
                if opcode in (Opcode.SCHEMA, Opcode.CHANNEL):
                    found.append(_PARSERS[opcode](self._file.read(length)))
                offset += 9 + length
        except _DECODE_ERRORS:
            return []
        return found

    # -- chunks --------------------------------------------------------------------------
    def open_chunk(self, offset: int,
                   length: int) -> tuple[ChunkCheck, Iterator[Schema | Channel | Message]]:
        """Check the chunk an index points at (``length``: the whole record); its records, lazily.

        The chunk is checked whole first (:func:`check_chunk`), so the records come from a
        sound chunk; they are decoded one at a time as the iterator is advanced.
        """
        self.check_chunk_index(offset, length)
        try:
            chunk = parse_chunk(self.read_at(offset + 9, length - 9))
            found = check_chunk(chunk, max_bytes=self.max_chunk_bytes)
        except McapFormatError as exc:
            raise McapFormatError(f'chunk at byte {offset}: {exc}') from exc
        except _DECODE_ERRORS as exc:
            raise McapFormatError(f'chunk at byte {offset}: {describe(exc)}') from exc
        return found, iter_chunk_records(chunk, max_bytes=self.max_chunk_bytes)

    def check_chunk_index(self, offset: int, length: int) -> None:
        """Raise unless a chunk record of ``length`` bytes (whole record) starts at ``offset``."""
        head = self.read_at(offset, 9)
        if len(head) < 9 or head[0] != Opcode.CHUNK:
            raise McapFormatError(f'chunk index points at byte {offset}, where no chunk starts')
        body_length = struct.unpack_from('<Q', head, 1)[0]
        if 9 + body_length != length or offset + length > self.size:
            raise McapFormatError(f'chunk at byte {offset}: record length {body_length} does '
                                  f'not match its index ({length} bytes) or the file')

    def _records_of(self, opcode: int, body: bytes) -> Iterator[Any]:
        """Check one top-level record whole; then its records (a chunk's, lazily)."""
        if opcode == Opcode.CHUNK:
            chunk = parse_chunk(body)
            check_chunk(chunk, max_bytes=self.max_chunk_bytes)
            return iter_chunk_records(chunk, max_bytes=self.max_chunk_bytes)
        if opcode not in _KNOWN_OPCODES:
            raise McapFormatError(f'unknown opcode 0x{opcode:02x}')
        record = parse_record(opcode, body)
        return iter(()) if record is None else iter((record,))

    def _next_chunk(self, start: int) -> int | None:
        """Offset of the next complete, valid chunk record at or after ``start``."""
        if self._map is None:
            self._map = mmap.mmap(self._file.fileno(), 0, access=mmap.ACCESS_READ)
        data = self._map
        pos = start
        while True:
            pos = data.find(bytes([Opcode.CHUNK]), pos)
            if pos < 0 or pos + 9 > self.size:
                return None
            length = struct.unpack_from('<Q', data, pos + 1)[0]
            if pos + 9 + length <= self.size and _plausible_chunk(data, pos + 9, length):
                try:
                    self._records_of(Opcode.CHUNK, data[pos + 9:pos + 9 + length])
                    return pos
                except _DECODE_ERRORS:
                    pass
            pos += 1

    # -- the data section ----------------------------------------------------------------
    def scan(self, *, recover: bool,
             end: int | None = None) -> Iterator[Schema | Channel | Message | Metadata | str]:
        """Yield the data section's records in file order; finally a str: why it stopped.

        ``recover``: first the schemas and channels of an intact summary, then the records;
        a damaged record (bad CRC, unparsable, impossible length) is skipped and the scan
        resumes at the next byte offset where a complete, valid chunk starts; the damaged
        spans are counted in the final str (``skipped ...``). Without ``recover`` the first
        problem raises :class:`McapFormatError` (every record length is checked against the
        file, or against ``end``: the summary start). The final str is '' for a data section
        closed by its DataEnd record.
        """
        limit = self.size if end is None else end
        if recover:
            yield from self.summary_records()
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
            if end is not None and offset >= end:
                if not recover:
                    raise McapFormatError(f'{self.name} is corrupt: the data section ends at '
                                          f'byte {offset} without a DataEnd record')
                yield done('')
                return
            head = self.read_at(offset, 9)
            if len(head) < 9:
                if not recover:
                    raise McapFormatError(f'{self.name} is corrupt: the data section ends at '
                                          f'byte {offset} without a DataEnd record')
                yield done('end of file without a summary (truncated)')
                return
            opcode, length = struct.unpack('<BQ', head)
            bad: str | None = None
            inner: Iterator[Any] = iter(())
            if offset + 9 + length > limit:
                bad = (f'record of {length} bytes at byte {offset} runs past the '
                       f'{"file" if end is None else "data section"} (truncated)')
            else:
                if opcode in (Opcode.DATA_END, Opcode.FOOTER):
                    yield done('')
                    return
                body = self._file.read(length)
                try:
                    inner = self._records_of(opcode, body)
                except _DECODE_ERRORS as exc:
                    bad = f'corrupt record at byte {offset}: {describe(exc)}'
            if bad is not None:
                if not recover:
                    raise McapFormatError(f'{self.name} is corrupt: {bad}')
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
