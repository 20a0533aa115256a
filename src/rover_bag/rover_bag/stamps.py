"""The time at the start of a CDR message (pure): the recorder's 'stamp' log-time policy."""
from __future__ import annotations

__all__ = ['is_stamped', 'stamp_ns_of']

# First field types whose CDR bytes start with a builtin_interfaces/Time (int32 sec,
# uint32 nanosec right after the 4-byte encapsulation header): the 'stamp' policy's stamps.
_STAMP_FIELD_TYPES = ('std_msgs/Header', 'builtin_interfaces/Time')


def stamp_ns_of(data: bytes) -> int | None:
    """Return the time at the start of a CDR message (``header.stamp``, a Clock's value), ns.

    For types whose first field is a ``std_msgs/Header`` or a ``builtin_interfaces/Time``:
    sec (int32) and nanosec (uint32) follow the 4-byte encapsulation header, in its byte
    order. None when the bytes are too short, the time is zero or negative, or nanosec is
    not below 1e9 (not a time).
    """
    if len(data) < 12:
        return None
    order = 'little' if data[1] & 1 else 'big'
    sec = int.from_bytes(data[4:8], order, signed=True)
    nanosec = int.from_bytes(data[8:12], order)
    if sec < 0 or nanosec >= 1_000_000_000 or (sec == 0 and nanosec == 0):
        return None
    return sec * 1_000_000_000 + nanosec


def is_stamped(msg_type: type) -> bool:
    """Tell whether a message class starts with a Header or a Time (see stamp_ns_of)."""
    try:
        fields = msg_type.get_fields_and_field_types()  # type: ignore[attr-defined]
    except AttributeError:
        return False
    first = next(iter(fields.values()), '')
    return first in _STAMP_FIELD_TYPES
