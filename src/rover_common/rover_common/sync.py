"""Exact-time synchroniser keyed by message stamp (message_filters is not available).

Pure: no rclpy. Messages are grouped by their stamp in integer nanoseconds; a group is
emitted when every topic has a message with that stamp. Emitted groups come out in stamp
order; when a group completes, older incomplete groups are dropped (and counted), as
``message_filters.TimeSynchronizer`` does. A message whose stamp is not newer than the
last emitted group is stale and rejected.

Reordering between topics is tolerated up to ``queue_size`` incomplete groups (the
reordering window of these inputs, in steps): each topic arrives in stamp order (one
reliable publisher), so once a newer group is complete every topic has moved past the
older ones, and an older group still incomplete can only have lost its message -- it was
not merely late. Beyond ``queue_size`` pending groups the oldest is dropped (``overflow``).
"""
from __future__ import annotations

from dataclasses import dataclass, field
from typing import Generic, Sequence, TypeVar

T = TypeVar('T')


class SyncError(ValueError):
    """Misuse of the synchroniser (unknown topic)."""


@dataclass
class SyncStats:
    """Counters of what the synchronizer emitted, dropped and rejected."""

    emitted: int = 0
    dropped_incomplete: int = 0
    rejected_stale: int = 0
    rejected_duplicate: int = 0
    overflow: int = 0


@dataclass
class ExactTimeSynchronizer(Generic[T]):
    """Group messages of ``topics`` that carry the same stamp (exact-time synchronizer)."""

    topics: Sequence[str]
    queue_size: int = 50
    stats: SyncStats = field(default_factory=SyncStats)
    last_emitted_ns: int | None = None
    _groups: dict[int, dict[str, T]] = field(default_factory=dict)

    def add(self, topic: str, stamp_ns: int, msg: T) -> tuple[str, list[tuple[int, dict[str, T]]]]:
        """Offer one message; returns (status, completed groups in stamp order).

        status is 'ok', 'stale' (not newer than the last emitted group) or 'duplicate'.
        """
        if topic not in self.topics:
            raise SyncError(f'unknown topic {topic!r}; expected one of {list(self.topics)}')
        if self.last_emitted_ns is not None and stamp_ns <= self.last_emitted_ns:
            self.stats.rejected_stale += 1
            return 'stale', []
        group = self._groups.setdefault(stamp_ns, {})
        if topic in group:
            self.stats.rejected_duplicate += 1
            return 'duplicate', []
        group[topic] = msg
        if len(self._groups) > self.queue_size:
            oldest = min(self._groups)
            del self._groups[oldest]
            self.stats.overflow += 1
        if len(group) < len(self.topics):
            return 'ok', []
        done = [(stamp_ns, self._groups.pop(stamp_ns))]
        for older in [s for s in self._groups if s < stamp_ns]:
            del self._groups[older]
            self.stats.dropped_incomplete += 1
        self.last_emitted_ns = stamp_ns
        self.stats.emitted += 1
        return 'ok', done

    def pending(self) -> int:
        """Return the number of incomplete groups waiting."""
        return len(self._groups)

