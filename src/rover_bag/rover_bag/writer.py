"""Streaming rosbag2-compatible MCAP writer (pure: no rclpy).

Layout matches what ``rosbag2_storage_mcap`` (Jazzy) writes:

* header profile ``ros2``;
* one schema per message type, named ``pkg/msg/Type``, encoding ``ros2msg``, data =
  full definition text (:func:`rover_bag.schema.message_definition`);
* one channel per topic, message encoding ``cdr``, metadata ``offered_qos_profiles``
  (YAML string, see :mod:`rover_bag.qos`) and ``topic_type_hash`` (``RIHS01_...``);
* messages: log time = receive time, publish time = the sender's source timestamp
  (both ns, as the caller gives them);
* zstd-compressed chunks with message indexes; summary with schemas, channels,
  statistics, chunk and metadata indexes;
* on close, a metadata record ``rosbag2`` with key ``serialized_metadata`` holding the
  bag-info YAML (metadata version 9) -- written just before the summary, as rosbag2's
  ``update_metadata`` does on close.

Memory is bounded by one chunk. Each completed chunk is handed to the OS at once
(unbuffered sink), and :meth:`BagWriter.flush_if_due` closes the open chunk after
``flush_interval_s``, so a SIGKILL loses at most the open chunk.

Write errors (a full disk, an I/O error, a file size limit) do not raise from
:meth:`BagWriter.write`: the first one is kept (:attr:`BagWriter.write_error`, naming the
path and the error), the file is cut back to the end of its last complete record, and
from then on nothing more is written: every message of the open chunk and every later one
is counted as lost (:attr:`BagWriter.lost_messages`). The file then reads with
``recover=True`` (CLI ``--recover``) and holds exactly :meth:`BagWriter.counts` messages.
A failure while opening raises :class:`WriterError` (one line, naming the path) and leaves
no file behind.
"""

from __future__ import annotations

import contextlib
import errno
import io
import os
import threading
import time
from dataclasses import dataclass, field
from importlib.metadata import PackageNotFoundError, version
from pathlib import Path
from typing import Any, Mapping, Sequence

from mcap.writer import CompressionType, Writer

from .qos import QosProfile, qos_profiles_to_yaml
from .schema import (
    SCHEMA_ENCODING,
    SchemaError,
    message_definition,
    normalize_type_name,
    type_hash,
)
from . import strict_yaml
from .strict_yaml import one_line

__all__ = [
    'BagWriter',
    'LIBRARY',
    'MESSAGE_ENCODING',
    'METADATA_NAME',
    'PROFILE',
    'TopicInfo',
    'WriterError',
    'WriterOptions',
]

PROFILE = 'ros2'
MESSAGE_ENCODING = 'cdr'
METADATA_NAME = 'rosbag2'
METADATA_KEY = 'serialized_metadata'
METADATA_VERSION = 9


def _pkg_version(name: str) -> str:
    try:
        return version(name)
    except PackageNotFoundError:
        return '0.0.0'


LIBRARY = f'rover_bag {_pkg_version("rover_bag")}; mcap-python {_pkg_version("mcap")}'


class WriterError(Exception):
    """The bag cannot be created or written (one line, of bounded length)."""

    def __init__(self, message: object) -> None:
        super().__init__(one_line(message))


@dataclass(frozen=True, kw_only=True)
class WriterOptions:
    """Chunking/compression; defaults keep little data at risk if the process is killed."""

    chunk_size: int = 256 * 1024
    compression: str = 'zstd'  # 'zstd' | 'none'
    flush_interval_s: float | None = 1.0
    overwrite: bool = False
    ros_distro: str = field(default_factory=lambda: os.environ.get('ROS_DISTRO', 'jazzy'))

    def __post_init__(self) -> None:
        if self.chunk_size <= 0:
            raise WriterError(f'chunk_size must be > 0, got {self.chunk_size}')
        if self.compression not in ('zstd', 'none'):
            raise WriterError(f"compression must be 'zstd' or 'none', got {self.compression!r}")
        if self.flush_interval_s is not None and self.flush_interval_s <= 0:
            raise WriterError(f'flush_interval_s must be > 0 or None, got {self.flush_interval_s}')


@dataclass(frozen=True, kw_only=True)
class TopicInfo:
    """rosbag2 ``TopicMetadata``."""

    name: str
    type: str
    serialization_format: str = MESSAGE_ENCODING
    offered_qos_profiles: tuple[QosProfile, ...] = ()
    type_description_hash: str = ''


class _Sink:
    """Unbuffered file sink: every ``write`` reaches the kernel before returning."""

    def __init__(self, path: Path, overwrite: bool) -> None:
        self._file = io.FileIO(path, 'w' if overwrite else 'x')
        self._pos = 0

    def write(self, data: bytes | bytearray | memoryview) -> int:
        view = memoryview(data)
        while view:
            written = self._file.write(view)
            if written is None:  # pragma: no cover - only for non-blocking files
                continue
            view = view[written:]
            self._pos += written
        return len(data)

    def tell(self) -> int:
        return self._pos

    def truncate(self, size: int) -> None:
        """Cut the file back to ``size`` bytes (drops a partly written record)."""
        self._file.truncate(size)
        self._pos = size

    def flush(self) -> None:
        pass

    def close(self) -> None:
        self._file.close()


def _os_error_text(exc: OSError) -> str:
    return exc.strerror or str(exc) or type(exc).__name__


def _missing_parents(path: Path) -> list[Path]:
    """Return the ancestors of ``path`` that do not exist yet, deepest first."""
    out = []
    parent = path.parent
    while not parent.exists() and parent != parent.parent:
        out.append(parent)
        parent = parent.parent
    return out


def _remove_dirs(dirs: list[Path]) -> None:
    """Remove directories this writer made (deepest first), if they are still empty."""
    for d in dirs:
        try:
            d.rmdir()
        except OSError:
            return


@dataclass
class _Topic:
    info: TopicInfo
    channel_id: int
    written: int = 0  # in chunks that reached the file
    pending: int = 0  # in the open chunk
    lost: int = 0     # accepted, but not in the file: a write error


class BagWriter:
    """Write one rosbag2-style ``.mcap`` file. Thread-safe; usable as a context manager.

    I/O errors after opening are kept, not raised (module docstring): check
    :attr:`write_error` and :attr:`lost_messages`; leaving a ``with`` block raises
    :class:`WriterError` when there was one.
    """

    def __init__(self, path: str | os.PathLike[str], *,
                 options: WriterOptions = WriterOptions(),
                 custom_data: Mapping[str, str] | None = None) -> None:
        self.path = Path(path)
        self._options = options
        self._custom_data = dict(custom_data or {})
        self._lock = threading.Lock()
        self._topics: dict[str, _Topic] = {}
        self._schemas: dict[str, int] = {}
        self._start_ns: int | None = None
        self._end_ns = 0
        self._message_count = 0
        self._open_chunk_since: float | None = None
        self._closed = False
        self._error: str | None = None
        self._lost_after_error = 0
        made = _missing_parents(self.path)
        self._made_dirs = made
        created = False
        try:
            self.path.parent.mkdir(parents=True, exist_ok=True)
        except FileExistsError as exc:  # an ancestor is a file
            raise WriterError(f'cannot create {self.path}: {os.strerror(errno.ENOTDIR)}') from exc
        except OSError as exc:
            _remove_dirs(made)
            raise WriterError(f'cannot create {self.path}: {_os_error_text(exc)}') from exc
        try:
            self._sink = _Sink(self.path, options.overwrite)
            created = True
            self._mcap = Writer(
                self._sink,
                chunk_size=options.chunk_size,
                compression=(CompressionType.ZSTD if options.compression == 'zstd'
                             else CompressionType.NONE),
            )
            self._mcap.start(profile=PROFILE, library=LIBRARY)
        except FileExistsError as exc:
            raise WriterError(
                f'{self.path} already exists (pass overwrite=True to replace it)'
            ) from exc
        except OSError as exc:
            if created:  # no empty or partial file is left behind
                self._sink.close()
                self.path.unlink(missing_ok=True)
            _remove_dirs(made)
            raise WriterError(f'cannot create {self.path}: {_os_error_text(exc)}') from exc

    # -- write errors ---------------------------------------------------------------
    @property
    def write_error(self) -> str | None:
        """The first write error, ``'cannot write to PATH: reason'``; None while there is none."""
        return self._error

    @property
    def lost_messages(self) -> int:
        """Messages accepted by :meth:`write` that are not in the file (a write error)."""
        with self._lock:
            return sum(t.lost for t in self._topics.values())

    def lost_counts(self) -> dict[str, int]:
        """Messages lost to a write error, per topic."""
        with self._lock:
            return {name: t.lost for name, t in self._topics.items()}

    def _run(self, op: Any, *args: Any, **kwargs: Any) -> bool:
        """Run one mcap-writer operation; False (and the writer failed) on an OSError.

        When the operation wrote anything, the open chunk went with it (the mcap writer
        writes a chunk whole, or writes only a metadata record, which :meth:`add_metadata`
        accounts for itself).
        """
        if self._error is not None:
            return False
        start = self._sink.tell()
        try:
            op(*args, **kwargs)
        except OSError as exc:
            self._fail(exc, start)
            return False
        return True

    def _fail(self, exc: OSError, good_size: int) -> None:
        """Keep the first error, cut the file back to ``good_size``, count the open chunk lost."""
        self._error = f'cannot write to {self.path}: {_os_error_text(exc)}'
        try:
            self._sink.truncate(good_size)
        except OSError:
            pass  # the partial record stays; a recovery scan stops at it
        for t in self._topics.values():
            t.lost += t.pending
            t.pending = 0
        self._open_chunk_since = None

    def _run_chunked(self, op: Any, *args: Any, **kwargs: Any) -> bool:
        """:meth:`_run` for an operation that may write the open chunk (if it writes at all)."""
        start = self._sink.tell() if self._error is None else 0
        if not self._run(op, *args, **kwargs):
            return False
        if self._sink.tell() != start:
            self._chunk_written()
        return True

    def _chunk_written(self) -> None:
        for t in self._topics.values():
            t.written += t.pending
            t.pending = 0
        self._open_chunk_since = None

    # -- topics ---------------------------------------------------------------------
    def add_topic(self, info: TopicInfo) -> int:
        """Register a topic (idempotent by name); returns its channel id.

        After a write error the topic is only counted (its messages as lost); its channel
        id is then 0.
        """
        with self._lock:
            self._check_open()
            existing = self._topics.get(info.name)
            if existing is not None:
                if normalize_type_name(existing.info.type) != normalize_type_name(info.type):
                    raise WriterError(
                        f'topic {info.name!r} already registered with type '
                        f'{existing.info.type!r}, not {info.type!r}')
                return existing.channel_id
            try:
                type_name = normalize_type_name(info.type)
                text = message_definition(type_name) if type_name not in self._schemas else ''
                hash_ = info.type_description_hash or type_hash(type_name)
            except SchemaError as exc:
                raise WriterError(f'cannot record topic {info.name!r}: {exc}') from exc
            info = TopicInfo(name=info.name, type=type_name,
                             serialization_format=info.serialization_format,
                             offered_qos_profiles=tuple(info.offered_qos_profiles),
                             type_description_hash=hash_)
            topic = _Topic(info=info, channel_id=0)
            self._topics[info.name] = topic
            if type_name not in self._schemas:
                ids: list[int] = []
                if not self._run_chunked(lambda: ids.append(self._mcap.register_schema(
                        name=type_name, encoding=SCHEMA_ENCODING, data=text.encode('utf-8')))):
                    return 0
                self._schemas[type_name] = ids[0]
            ids = []
            if self._run_chunked(lambda: ids.append(self._mcap.register_channel(
                    topic=info.name, message_encoding=info.serialization_format,
                    schema_id=self._schemas[type_name],
                    metadata={
                        'offered_qos_profiles': qos_profiles_to_yaml(info.offered_qos_profiles),
                        'topic_type_hash': hash_,
                    }))):
                topic.channel_id = ids[0]
            return topic.channel_id

    def has_topic(self, name: str) -> bool:
        """Return True once topic ``name`` has a channel."""
        with self._lock:
            return name in self._topics

    # -- metadata -------------------------------------------------------------------
    def add_metadata(self, name: str, data: Mapping[str, str]) -> None:
        """Write an MCAP metadata record ``name`` (string keys and values) right away.

        For run context (e.g. the parameter and scenario text of a run); it reaches the
        file at once, so a recovered (killed) recording still has it. The name
        ``rosbag2`` is reserved for the bag-info record written on close. A later record
        with the same name supersedes an earlier one for :meth:`BagReader.metadata`.
        A write error is kept (:attr:`write_error`), not raised.
        """
        if not isinstance(name, str) or not name:
            raise WriterError(f'metadata name must be a non-empty string, got {name!r}')
        if name == METADATA_NAME:
            raise WriterError(f'metadata name {METADATA_NAME!r} is reserved for the bag info')
        items = dict(data)
        for key, value in items.items():
            if not isinstance(key, str) or not isinstance(value, str):
                raise WriterError(f'metadata {name!r}: keys and values must be strings, '
                                  f'got {key!r}: {type(value).__name__}')
        with self._lock:
            self._check_open()
            self._run(self._mcap.add_metadata, name, items)  # the open chunk is not written

    # -- messages -------------------------------------------------------------------
    def write(self, topic: str, data: bytes, *, log_time_ns: int,
              publish_time_ns: int | None = None) -> None:
        """Append one serialized (CDR) message of a registered topic.

        Raises WriterError for a misuse (unknown topic, negative time, closed writer); a
        write error is kept (:attr:`write_error`) and the message counted as lost.
        """
        with self._lock:
            self._check_open()
            entry = self._topics.get(topic)
            if entry is None:
                raise WriterError(f'topic {topic!r} was not registered with add_topic()')
            if log_time_ns < 0:
                raise WriterError(f'negative log time {log_time_ns} on {topic!r}')
            if self._error is not None:
                entry.lost += 1
                return
            entry.pending += 1  # in the open chunk (lost with it if it cannot be written)
            if not self._run_chunked(  # a full chunk is written, this message in it
                    self._mcap.add_message, channel_id=entry.channel_id, log_time=log_time_ns,
                    data=bytes(data),
                    publish_time=log_time_ns if publish_time_ns is None else publish_time_ns):
                return
            self._message_count += 1
            self._start_ns = (
                log_time_ns if self._start_ns is None else min(self._start_ns, log_time_ns)
            )
            self._end_ns = max(self._end_ns, log_time_ns)
            if self._open_chunk_since is None and entry.pending:
                self._open_chunk_since = time.monotonic()
            self._flush_if_due_locked()

    def flush(self) -> None:
        """Close the open chunk and hand it to the OS (a write error is kept, not raised)."""
        with self._lock:
            if not self._closed:
                self._flush_locked()

    def flush_if_due(self) -> None:
        """Call periodically: flushes when the open chunk is older than ``flush_interval_s``."""
        with self._lock:
            if not self._closed:
                self._flush_if_due_locked()

    def _flush_if_due_locked(self) -> None:
        interval = self._options.flush_interval_s
        since = self._open_chunk_since
        if interval is not None and since is not None and time.monotonic() - since >= interval:
            self._flush_locked()

    def _flush_locked(self) -> bool:
        if self._run(self._mcap.flush):
            self._chunk_written()
            return True
        return False

    # -- info -----------------------------------------------------------------------
    def counts(self) -> dict[str, int]:
        """Messages in the file or in its open chunk, per topic (not those lost)."""
        with self._lock:
            return {name: t.written + t.pending for name, t in self._topics.items()}

    @property
    def closed(self) -> bool:
        """True once :meth:`close` was called (finalised unless :attr:`write_error`)."""
        return self._closed

    def bag_metadata(self) -> dict[str, Any]:
        """rosbag2 ``BagMetadata`` (version 9) as a YAML-ready dict."""
        with self._lock:
            return self._bag_metadata_locked()

    def _bag_metadata_locked(self) -> dict[str, Any]:
        start = self._start_ns or 0
        duration = self._end_ns - start if self._message_count else 0
        count = sum(t.written + t.pending for t in self._topics.values())
        topics: list[dict[str, Any]] = [
            {
                'topic_metadata': {
                    'name': t.info.name,
                    'type': t.info.type,
                    'serialization_format': t.info.serialization_format,
                    'offered_qos_profiles': [p.to_dict() for p in t.info.offered_qos_profiles],
                    'type_description_hash': t.info.type_description_hash,
                },
                'message_count': t.written + t.pending,
            }
            for t in self._topics.values()
        ]
        return {
            'version': METADATA_VERSION,
            'storage_identifier': 'mcap',
            'duration': {'nanoseconds': duration},
            'starting_time': {'nanoseconds_since_epoch': start},
            'message_count': count,
            'topics_with_message_count': topics,
            'compression_format': '',
            'compression_mode': '',
            'relative_file_paths': [self.path.name],
            'files': [{
                'path': self.path.name,
                'starting_time': {'nanoseconds_since_epoch': start},
                'duration': {'nanoseconds': duration},
                'message_count': count,
            }],
            'custom_data': dict(self._custom_data),
            'ros_distro': self._options.ros_distro,
        }

    # -- lifecycle ------------------------------------------------------------------
    def close(self) -> None:
        """Write the ``rosbag2`` metadata record and the summary; idempotent.

        After a write error nothing more is written: the file keeps its complete chunks
        (read it with ``recover=True``). A write error while finalising is kept the same
        way (the last chunk is in the file if it could be written). Never raises for I/O;
        check :attr:`write_error`.
        """
        with self._lock:
            if self._closed:
                return
            self._closed = True
            try:
                if self._flush_locked():
                    serialized = strict_yaml.dump(self._bag_metadata_locked(), sort_keys=False,
                                                default_flow_style=False)
                    if self._run(self._mcap.add_metadata, METADATA_NAME,
                                 {METADATA_KEY: serialized}):
                        self._run(self._mcap.finish)
            finally:
                try:
                    self._sink.close()
                except OSError as exc:  # e.g. a delayed write error of a network file system
                    if self._error is None:
                        self._error = f'cannot write to {self.path}: {_os_error_text(exc)}'

    def discard(self) -> None:
        """Close without finalising and remove the file (and the directories it made).

        For a recording that never started (its caller failed to set up): no empty bag is
        left behind.
        """
        with self._lock:
            if not self._closed:
                self._closed = True
                with contextlib.suppress(OSError):
                    self._sink.close()
            with contextlib.suppress(OSError):
                self.path.unlink(missing_ok=True)
        _remove_dirs(self._made_dirs)

    def _check_open(self) -> None:
        if self._closed:
            raise WriterError(f'{self.path} is already closed')

    def __enter__(self) -> BagWriter:
        return self

    def __exit__(self, exc_type: object, *exc: object) -> None:
        self.close()
        if exc_type is None and self._error is not None:
            raise WriterError(f'{self._error} ({self.lost_messages} messages lost)')


def write_messages(path: str | os.PathLike[str], topics: Sequence[TopicInfo],
                   messages: Sequence[tuple[str, int, bytes]], *,
                   options: WriterOptions = WriterOptions()) -> None:
    """Write ``(topic, log_time_ns, data)`` tuples in one go (for tests and tools)."""
    with BagWriter(path, options=options) as writer:
        for info in topics:
            writer.add_topic(info)
        for topic, log_time_ns, data in messages:
            writer.write(topic, data, log_time_ns=log_time_ns)

