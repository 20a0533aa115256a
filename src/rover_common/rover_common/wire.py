"""Pure CDR codec for the graph's messages (no rclpy): the one place where layouts live.

The nodes publish ``bytes`` (``publisher.publish(data)``) and subscribe with ``raw=True``;
this module turns those bytes into small frozen value types and back. It depends only on
``struct`` and never imports a ROS package.

Wire format (ROS 2 Jazzy, rmw default: XCDR1 / "plain CDR", little endian)
---------------------------------------------------------------------------
* A 4-byte encapsulation header starts every message: representation id ``00 01``
  (CDR_LE) and two option bytes (written ``00 00``; ignored on decode, they only carry
  the DDS padding hint). Any other representation id (big endian ``00 00``, XCDR2
  ``00 07``, parameter lists ...) raises :class:`WireError`.
* Offsets below are *body* offsets, counted from the byte after that header; each
  primitive is aligned to its own size relative to the body (uint32/int32 -> 4,
  float64 -> 8). Padding bytes carry no meaning: rclpy (Fast-CDR) leaves them
  uninitialised, so the decoder never looks at them and the encoder writes zeros
  (as ``rosbags`` does).
* ``builtin_interfaces/Time`` = int32 sec @0, uint32 nanosec @4.
* ``std_msgs/Header`` = Time, then string frame_id: uint32 length L @8 *counting the NUL*,
  then L bytes (UTF-8, last one NUL) @12. The string ends at 12 + L.
* ``Pose`` = Point(x, y, z) + Quaternion(x, y, z, w): 7 float64, so the first double of a
  stamped message sits at ``align8(12 + L)``; Twist/Accel = linear xyz + angular xyz,
  Wrench = force xyz + torque xyz, Vector3 = xyz.
* ``PoseArray`` = Header, uint32 count @``align4(12 + L)``, then count Poses from
  ``align8(count_offset + 4)``. With count 0 there is no double and so no pad after it.
* ``PoseWithCovarianceStamped`` = Header, Pose, float64[36] covariance (row-major 6x6 over
  x, y, z, rot x, rot y, rot z): a fixed array, no count.
* Every body here ends 4-aligned. Decoders accept trailing bytes only up to the next
  multiple of 4 of the body length (i.e. never, for these types) and reject the rest.

Conventions (ours)
------------------
* Stamps are integer nanoseconds ``sec * 10**9 + nanosec``. Encoding splits with floor
  division, so a negative stamp gets a negative ``sec`` and ``0 <= nanosec < 10**9``
  (the builtin_interfaces rule, same as ``rover_common.codec.ns_to_stamp``). The encodable
  range is int32 sec: ``[-2**31 * 10**9, 2**31 * 10**9 - 1]``. A decoded ``nanosec >= 10**9``
  is a malformed stamp and raises :class:`WireError`.
* frame_id must not contain NUL (rclpy would silently cut it there); both ways reject it.
* Every value type is a flat NamedTuple whose fields are exactly the arguments of its
  encoder, so ``encode(*decode(data)) == data`` up to padding bytes; :data:`CODECS` maps each
  ROS type name to that ``(encode, decode)`` pair.
* Sign conventions (yaw, thrust, torque) are not applied here: see ``rover_common.codec``.

Speed
-----
Formats are precompiled ``struct.Struct`` objects cached per frame_id length (and pose
count); frame ids are cached both ways (str -> UTF-8 + NUL, and validated bytes -> str), so a
stamped message is one ``pack`` to encode and, once its frame_id was seen, one
``unpack_from`` to decode. Caches are bounded (256 entries each); beyond that nothing is
cached and the result is the same. The checked decode path is the specification; the fast
path only short-cuts inputs that path already accepted (same length, same frame bytes).
"""
from __future__ import annotations

import functools
import operator
import struct
from typing import Any, Callable, Iterable, NamedTuple, Sequence, TypeVar

__all__ = [
    'WireError', 'Clock', 'Pose', 'PoseStamped', 'TwistStamped', 'WrenchStamped',
    'AccelStamped', 'Vector3Stamped', 'PoseArray', 'PointArray',
    'PoseWithCovarianceStamped', 'encode_clock', 'encode_pose_stamped',
    'encode_twist_stamped', 'encode_wrench_stamped', 'encode_accel_stamped',
    'encode_vector3_stamped', 'encode_pose_array', 'encode_point_array',
    'encode_pose_with_covariance_stamped', 'decode_stamp', 'decode_clock',
    'decode_pose_stamped', 'decode_twist_stamped', 'decode_wrench_stamped',
    'decode_accel_stamped', 'decode_vector3_stamped', 'decode_pose_array',
    'decode_point_array', 'decode_pose_with_covariance_stamped', 'CODECS',
]


class WireError(ValueError):
    """Malformed CDR bytes, or a value that cannot be encoded."""


# ----------------------------------------------------------------------------- value types

class Clock(NamedTuple):
    """``rosgraph_msgs/msg/Clock``: the clock value in integer nanoseconds."""

    stamp_ns: int


class Pose(NamedTuple):
    """``geometry_msgs/msg/Pose``: position (m) and orientation quaternion."""

    x: float
    y: float
    z: float
    qx: float
    qy: float
    qz: float
    qw: float


class PoseStamped(NamedTuple):
    """``geometry_msgs/msg/PoseStamped``, flattened."""

    stamp_ns: int
    frame_id: str
    x: float
    y: float
    z: float
    qx: float
    qy: float
    qz: float
    qw: float


class TwistStamped(NamedTuple):
    """``geometry_msgs/msg/TwistStamped``, flattened (m/s, rad/s)."""

    stamp_ns: int
    frame_id: str
    linear_x: float
    linear_y: float
    linear_z: float
    angular_x: float
    angular_y: float
    angular_z: float


class WrenchStamped(NamedTuple):
    """``geometry_msgs/msg/WrenchStamped``, flattened (N, N m)."""

    stamp_ns: int
    frame_id: str
    force_x: float
    force_y: float
    force_z: float
    torque_x: float
    torque_y: float
    torque_z: float


class AccelStamped(NamedTuple):
    """``geometry_msgs/msg/AccelStamped``, flattened (m/s^2, rad/s^2)."""

    stamp_ns: int
    frame_id: str
    linear_x: float
    linear_y: float
    linear_z: float
    angular_x: float
    angular_y: float
    angular_z: float


class Vector3Stamped(NamedTuple):
    """``geometry_msgs/msg/Vector3Stamped``, flattened."""

    stamp_ns: int
    frame_id: str
    x: float
    y: float
    z: float


class PoseArray(NamedTuple):
    """``geometry_msgs/msg/PoseArray``: header and a tuple of :class:`Pose`."""

    stamp_ns: int
    frame_id: str
    poses: tuple[Pose, ...]


class PointArray(NamedTuple):
    """A PoseArray read as planar points: ``(x, y)`` pairs; z and orientation dropped."""

    stamp_ns: int
    frame_id: str
    xy_points: tuple[tuple[float, float], ...]


class PoseWithCovarianceStamped(NamedTuple):
    """``geometry_msgs/msg/PoseWithCovarianceStamped``, flattened; 36 covariance entries."""

    stamp_ns: int
    frame_id: str
    x: float
    y: float
    z: float
    qx: float
    qy: float
    qz: float
    qw: float
    covariance: tuple[float, ...]


# ----------------------------------------------------------------------------- layout helpers

_ENCAP = b'\x00\x01\x00\x00'
_NS = 1_000_000_000
_REPRESENTATIONS = {
    b'\x00\x00': 'CDR_BE', b'\x00\x01': 'CDR_LE', b'\x00\x02': 'PL_CDR_BE',
    b'\x00\x03': 'PL_CDR_LE', b'\x00\x06': 'CDR2_BE', b'\x00\x07': 'CDR2_LE',
    b'\x00\x08': 'D_CDR2_BE', b'\x00\x09': 'D_CDR2_LE', b'\x00\x0a': 'PL_CDR2_BE',
    b'\x00\x0b': 'PL_CDR2_LE',
}
_CACHE_MAX = 256                                     # ours: bound on every format cache
_tuple_new = tuple.__new__
T = TypeVar('T', bound=tuple[Any, ...])
_CLOCK = struct.Struct('<4siI')                      # encapsulation, sec, nanosec
_PREFIX = struct.Struct('<2s2xiII')                  # encapsulation id, sec, nanosec, L
_STAMP = struct.Struct('<2s2xiI')
_U32 = struct.Struct('<I')
_frame_bytes: dict[str, bytes] = {}                  # frame_id -> UTF-8 + NUL
_frame_names: dict[bytes, str] = {}                  # UTF-8 + NUL -> frame_id (validated)
_whole_structs: dict[tuple[int, int], struct.Struct] = {}   # decode: (L, n doubles) -> all


def _pad8(body_offset: int) -> int:
    """Return the bytes needed to align a body offset to 8."""
    return -body_offset % 8


def _frame(frame_id: str) -> bytes:
    """Return frame_id as CDR string payload (UTF-8 plus NUL), cached for common ids."""
    data = _frame_bytes.get(frame_id)
    if data is None:
        if not isinstance(frame_id, str):
            raise WireError(f'frame_id must be str, got {type(frame_id).__name__}')
        if '\x00' in frame_id:
            raise WireError(f'frame_id {frame_id!r} contains NUL')
        try:
            data = frame_id.encode('utf-8') + b'\x00'
        except UnicodeEncodeError as exc:
            raise WireError(f'frame_id {frame_id!r} is not encodable as UTF-8') from exc
        if len(_frame_bytes) < _CACHE_MAX:
            _frame_bytes[frame_id] = data
            _frame_names.setdefault(data, frame_id)
    return data


for _common in ('map', 'base_link', 'odom', ''):
    _frame(_common)


@functools.lru_cache(maxsize=_CACHE_MAX)
def _stamped_struct(length: int, n_doubles: int) -> struct.Struct:
    """Return the (cached) Struct: encapsulation, stamp, string of length L, n doubles."""
    return struct.Struct(f'<4siII{length}s{_pad8(12 + length)}x{n_doubles}d')


@functools.lru_cache(maxsize=_CACHE_MAX)
def _array_head(length: int) -> struct.Struct:
    """Return the (cached) Struct of a PoseArray up to and including its count."""
    return struct.Struct(f'<4siII{length}s{-(12 + length) % 4}xI')


@functools.lru_cache(maxsize=_CACHE_MAX)
def _doubles(n: int) -> struct.Struct:
    """Return the (cached) Struct of n float64."""
    return struct.Struct(f'<{n}d')


def _split_stamp(stamp_ns: int) -> tuple[int, int]:
    """Split integer nanoseconds into (sec, nanosec) with 0 <= nanosec < 1e9."""
    if stamp_ns.__class__ is not int:
        try:
            if isinstance(stamp_ns, bool):
                raise TypeError('bool')
            stamp_ns = operator.index(stamp_ns)         # numpy integers are fine
        except TypeError:
            raise WireError(f'stamp_ns must be int nanoseconds, got {stamp_ns!r}') from None
    sec, nanosec = divmod(stamp_ns, _NS)
    if not -2**31 <= sec < 2**31:
        raise WireError(f'stamp_ns {stamp_ns} is outside the int32-seconds range')
    return sec, nanosec


def _encode_error(what: str, exc: Exception) -> WireError:
    """Wrap a struct packing error of a bad field value."""
    return WireError(f'cannot encode {what}: {exc}')


def _bad_rep(data: bytes | memoryview) -> WireError:
    """Describe a rejected encapsulation header."""
    rep = bytes(data[:2])
    name = _REPRESENTATIONS.get(rep, 'unknown')
    return WireError(f'encapsulation {rep.hex(" ")} ({name}) is not supported; only '
                     'little-endian plain CDR (00 01) is accepted')


def _header(data: bytes | memoryview) -> tuple[int, str, int]:
    """Decode encapsulation + Header; return (stamp_ns, frame_id, end body offset)."""
    size = len(data)
    if size < 16:
        raise WireError(f'message too short for a Header: {size} bytes, need at least 16')
    rep, sec, nanosec, length = _PREFIX.unpack_from(data)
    if rep != b'\x00\x01':
        raise _bad_rep(data)
    if nanosec >= _NS:
        raise WireError(f'stamp nanosec {nanosec} is out of range [0, 1e9)')
    end = 16 + length
    if end > size:
        raise WireError(f'frame_id length {length} exceeds the {size - 16} bytes left')
    raw = data[16:end]
    if raw.__class__ is not bytes:                   # memoryview / bytearray input
        raw = bytes(raw)
    frame_id = _frame_names.get(raw)                 # a frame id seen before: valid
    if frame_id is None:
        frame_id = _frame_name(raw)
    return sec * _NS + nanosec, frame_id, end - 4


def _frame_name(raw: bytes) -> str:
    """Validate a CDR string payload (UTF-8 plus NUL) and return it as str."""
    if not raw:
        raise WireError('frame_id string length 0: the length must count the NUL')
    if raw[-1] != 0:
        raise WireError('frame_id is not NUL-terminated')
    try:
        frame_id = str(raw[:-1], 'utf-8')
    except UnicodeDecodeError as exc:
        raise WireError(f'frame_id is not UTF-8: {exc}') from exc
    if '\x00' in frame_id:
        raise WireError(f'frame_id {frame_id!r} contains NUL')
    if len(_frame_names) < _CACHE_MAX:
        _frame_names[raw] = frame_id
    return frame_id


def _check_end(size: int, body_end: int, typename: str) -> None:
    """Reject bytes beyond the body and its padding to a multiple of 4."""
    extra = size - 4 - body_end
    if extra > -body_end % 4:
        raise WireError(f'{typename}: {extra} trailing bytes after the message end')


def _stamped_doubles(data: bytes | memoryview, n: int,
                     typename: str) -> tuple[int, str, tuple[float, ...]]:
    """Decode a Header followed by n float64; return (stamp_ns, frame_id, doubles).

    Fast path: one cached Struct for the whole message of this frame_id length, used when
    the size matches exactly and the frame_id bytes are a validated one; anything else
    takes the checked path, which raises the precise error (or succeeds and fills caches).
    """
    if len(data) >= 16:
        st = _whole_structs.get((_U32.unpack_from(data, 12)[0], n))
        if st is not None and st.size == len(data):
            v = st.unpack_from(data)                 # rep, sec, nanosec, raw frame, doubles
            frame_id = _frame_names.get(v[3])
            if v[0] == b'\x00\x01' and v[2] < _NS and frame_id is not None:
                return v[1] * _NS + v[2], frame_id, v[4:]
    stamp_ns, frame_id, body = _header(data)
    length = body - 12
    body += -body % 8
    end = body + 8 * n
    size = len(data)
    if size - 4 < end:
        raise WireError(f'{typename} truncated: {size} bytes, need {end + 4}')
    if size - 4 != end:
        _check_end(size, end, typename)
    if len(_whole_structs) < _CACHE_MAX:
        _whole_structs[(length, n)] = struct.Struct(f'<2s2xiI4x{length}s{body - 12 - length}x'
                                                    f'{n}d')
    return stamp_ns, frame_id, _doubles(n).unpack_from(data, body + 4)


# ----------------------------------------------------------------------------- encoders

def encode_clock(stamp_ns: int) -> bytes:
    """Encode ``rosgraph_msgs/msg/Clock`` at ``stamp_ns`` integer nanoseconds."""
    sec, nanosec = _split_stamp(stamp_ns)
    return _CLOCK.pack(_ENCAP, sec, nanosec)


def encode_pose_stamped(stamp_ns: int, frame_id: str, x: float, y: float, z: float,
                        qx: float, qy: float, qz: float, qw: float) -> bytes:
    """Encode ``geometry_msgs/msg/PoseStamped``: position (m) and quaternion."""
    sec, nanosec = _split_stamp(stamp_ns)
    fb = _frame(frame_id)
    try:
        return _stamped_struct(len(fb), 7).pack(_ENCAP, sec, nanosec, len(fb), fb,
                                                x, y, z, qx, qy, qz, qw)
    except struct.error as exc:
        raise _encode_error('PoseStamped', exc) from exc


def _encode_six(typename: str, stamp_ns: int, frame_id: str, a: float, b: float, c: float,
                d: float, e: float, f: float) -> bytes:
    """Encode a Header followed by two Vector3 (Twist, Wrench, Accel)."""
    sec, nanosec = _split_stamp(stamp_ns)
    fb = _frame(frame_id)
    try:
        return _stamped_struct(len(fb), 6).pack(_ENCAP, sec, nanosec, len(fb), fb,
                                                a, b, c, d, e, f)
    except struct.error as exc:
        raise _encode_error(typename, exc) from exc


def encode_twist_stamped(stamp_ns: int, frame_id: str, linear_x: float, linear_y: float,
                         linear_z: float, angular_x: float, angular_y: float,
                         angular_z: float) -> bytes:
    """Encode ``geometry_msgs/msg/TwistStamped``: linear (m/s), angular (rad/s)."""
    return _encode_six('TwistStamped', stamp_ns, frame_id, linear_x, linear_y, linear_z,
                       angular_x, angular_y, angular_z)


def encode_wrench_stamped(stamp_ns: int, frame_id: str, force_x: float, force_y: float,
                          force_z: float, torque_x: float, torque_y: float,
                          torque_z: float) -> bytes:
    """Encode ``geometry_msgs/msg/WrenchStamped``: force (N), torque (N m)."""
    return _encode_six('WrenchStamped', stamp_ns, frame_id, force_x, force_y, force_z,
                       torque_x, torque_y, torque_z)


def encode_accel_stamped(stamp_ns: int, frame_id: str, linear_x: float, linear_y: float,
                         linear_z: float, angular_x: float, angular_y: float,
                         angular_z: float) -> bytes:
    """Encode ``geometry_msgs/msg/AccelStamped``: linear (m/s^2), angular (rad/s^2)."""
    return _encode_six('AccelStamped', stamp_ns, frame_id, linear_x, linear_y, linear_z,
                       angular_x, angular_y, angular_z)


def encode_vector3_stamped(stamp_ns: int, frame_id: str, x: float, y: float,
                           z: float) -> bytes:
    """Encode ``geometry_msgs/msg/Vector3Stamped``."""
    sec, nanosec = _split_stamp(stamp_ns)
    fb = _frame(frame_id)
    try:
        return _stamped_struct(len(fb), 3).pack(_ENCAP, sec, nanosec, len(fb), fb, x, y, z)
    except struct.error as exc:
        raise _encode_error('Vector3Stamped', exc) from exc


def _encode_array(stamp_ns: int, frame_id: str, flat: Sequence[float], n: int) -> bytes:
    """Encode a PoseArray from its n poses flattened to 7 n doubles."""
    sec, nanosec = _split_stamp(stamp_ns)
    fb = _frame(frame_id)
    length = len(fb)
    try:
        head = _array_head(length).pack(_ENCAP, sec, nanosec, length, fb, n)
        if not n:
            return head
        # the count ends 4-aligned; the first double needs 8 (relative to the body)
        pad = b'\x00\x00\x00\x00' if (len(head) - 4) % 8 else b''
        return head + pad + _doubles(7 * n).pack(*flat)
    except struct.error as exc:
        raise _encode_error('PoseArray', exc) from exc


def encode_pose_array(stamp_ns: int, frame_id: str, poses: Iterable[Sequence[float]]) -> bytes:
    """Encode ``geometry_msgs/msg/PoseArray`` from 7-sequences (x, y, z, qx, qy, qz, qw)."""
    flat: list[float] = []
    n = 0
    try:
        for pose in poses:
            if len(pose) != 7:
                raise WireError(f'pose {n} has {len(pose)} entries, need 7 '
                                '(x, y, z, qx, qy, qz, qw)')
            flat.extend(pose)
            n += 1
    except TypeError as exc:
        raise WireError(f'poses must be 7-sequences: {exc}') from exc
    return _encode_array(stamp_ns, frame_id, flat, n)


def encode_point_array(stamp_ns: int, frame_id: str,
                       xy_points: Iterable[Sequence[float]]) -> bytes:
    """Encode planar (x, y) points as a PoseArray with z = 0 and identity orientation."""
    flat: list[float] = []
    extend = flat.extend
    try:
        for x, y in xy_points:
            extend((x, y, 0.0, 0.0, 0.0, 0.0, 1.0))
    except (TypeError, ValueError) as exc:
        raise WireError(f'xy_points must be (x, y) pairs: {exc}') from exc
    return _encode_array(stamp_ns, frame_id, flat, len(flat) // 7)


def encode_pose_with_covariance_stamped(stamp_ns: int, frame_id: str, x: float, y: float,
                                        z: float, qx: float, qy: float, qz: float, qw: float,
                                        covariance: Sequence[float]) -> bytes:
    """Encode ``geometry_msgs/msg/PoseWithCovarianceStamped``; covariance has 36 entries."""
    if len(covariance) != 36:
        raise WireError(f'covariance has {len(covariance)} entries, need 36 (row-major 6x6)')
    sec, nanosec = _split_stamp(stamp_ns)
    fb = _frame(frame_id)
    try:
        return _stamped_struct(len(fb), 43).pack(_ENCAP, sec, nanosec, len(fb), fb,
                                                 x, y, z, qx, qy, qz, qw, *covariance)
    except struct.error as exc:
        raise _encode_error('PoseWithCovarianceStamped', exc) from exc


# ----------------------------------------------------------------------------- decoders

def decode_stamp(data: bytes | memoryview) -> int:
    """Return the stamp (ns) of a Clock or any stamped message, reading only 12 bytes."""
    if len(data) < 12:
        raise WireError(f'message too short for a stamp: {len(data)} bytes, need 12')
    rep, sec, nanosec = _STAMP.unpack_from(data)
    if rep != b'\x00\x01':
        raise _bad_rep(data)
    if nanosec >= _NS:
        raise WireError(f'stamp nanosec {nanosec} is out of range [0, 1e9)')
    stamp_ns: int = sec * _NS + nanosec
    return stamp_ns


def decode_clock(data: bytes | memoryview) -> Clock:
    """Decode ``rosgraph_msgs/msg/Clock``."""
    stamp_ns = decode_stamp(data)
    if len(data) != 12:
        raise WireError(f'Clock: {len(data) - 12} trailing bytes after the message end')
    return _tuple_new(Clock, (stamp_ns,))


def _flat_decoder(cls: type[T]) -> Callable[[bytes | memoryview], T]:
    """Return the decoder of a stamped message of doubles only (``cls`` names its type).

    The number of doubles is ``cls``'s field count less the stamp and the frame.
    """
    n = len(cls._fields) - 2  # type: ignore[attr-defined]
    typename = cls.__name__

    def decode(data: bytes | memoryview) -> T:
        stamp_ns, frame_id, values = _stamped_doubles(data, n, typename)
        return _tuple_new(cls, (stamp_ns, frame_id) + values)

    decode.__name__ = decode.__qualname__ = f'decode_{cls.__name__}'
    decode.__doc__ = f'Decode ``geometry_msgs/msg/{typename}``.'
    return decode


decode_pose_stamped = _flat_decoder(PoseStamped)
decode_twist_stamped = _flat_decoder(TwistStamped)
decode_wrench_stamped = _flat_decoder(WrenchStamped)
decode_accel_stamped = _flat_decoder(AccelStamped)
decode_vector3_stamped = _flat_decoder(Vector3Stamped)


def decode_pose_with_covariance_stamped(data: bytes | memoryview) -> PoseWithCovarianceStamped:
    """Decode ``geometry_msgs/msg/PoseWithCovarianceStamped``."""
    stamp_ns, frame_id, v = _stamped_doubles(data, 43, 'PoseWithCovarianceStamped')
    return _tuple_new(PoseWithCovarianceStamped, (stamp_ns, frame_id) + v[:7] + (v[7:],))


def _array_doubles(data: bytes | memoryview) -> tuple[int, str, tuple[float, ...]]:
    """Decode a PoseArray into (stamp_ns, frame_id, 7 n doubles)."""
    stamp_ns, frame_id, body = _header(data)
    body += -body % 4
    size = len(data)
    if size - 4 < body + 4:
        raise WireError(f'PoseArray truncated before its count: {size} bytes')
    (n,) = _U32.unpack_from(data, body + 4)
    body += 4
    if not n:
        if size - 4 != body:
            _check_end(size, body, 'PoseArray')
        return stamp_ns, frame_id, ()
    body += -body % 8
    left = size - 4 - body
    if n > left // 56:
        raise WireError(f'PoseArray count {n} does not fit the {max(left, 0)} bytes left '
                        '(56 per pose)')
    end = body + 56 * n
    if size - 4 != end:
        _check_end(size, end, 'PoseArray')
    return stamp_ns, frame_id, _doubles(7 * n).unpack_from(data, body + 4)


def decode_pose_array(data: bytes | memoryview) -> PoseArray:
    """Decode ``geometry_msgs/msg/PoseArray`` into a tuple of :class:`Pose`."""
    stamp_ns, frame_id, flat = _array_doubles(data)
    poses = tuple([_tuple_new(Pose, flat[i:i + 7]) for i in range(0, len(flat), 7)])
    return _tuple_new(PoseArray, (stamp_ns, frame_id, poses))


def decode_point_array(data: bytes | memoryview) -> PointArray:
    """Decode a PoseArray as planar (x, y) points; z and orientation are dropped."""
    stamp_ns, frame_id, flat = _array_doubles(data)
    return _tuple_new(PointArray, (stamp_ns, frame_id, tuple(zip(flat[0::7], flat[1::7]))))


# ----------------------------------------------------------------------------- registry

CODECS: dict[str, tuple[Callable[..., bytes], Callable[[bytes | memoryview], tuple[Any, ...]]]] = {
    'rosgraph_msgs/msg/Clock': (encode_clock, decode_clock),
    'geometry_msgs/msg/PoseStamped': (encode_pose_stamped, decode_pose_stamped),
    'geometry_msgs/msg/TwistStamped': (encode_twist_stamped, decode_twist_stamped),
    'geometry_msgs/msg/WrenchStamped': (encode_wrench_stamped, decode_wrench_stamped),
    'geometry_msgs/msg/AccelStamped': (encode_accel_stamped, decode_accel_stamped),
    'geometry_msgs/msg/Vector3Stamped': (encode_vector3_stamped, decode_vector3_stamped),
    'geometry_msgs/msg/PoseArray': (encode_pose_array, decode_pose_array),
    'geometry_msgs/msg/PoseWithCovarianceStamped': (
        encode_pose_with_covariance_stamped, decode_pose_with_covariance_stamped),
}
"""ROS type name -> (encode, decode) with ``encode(*decode(data))`` re-encoding ``data``."""
