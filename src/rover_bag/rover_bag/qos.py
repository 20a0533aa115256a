"""QoS profiles as rosbag2 (Jazzy, bag metadata version 9) serialises them.

Pure module (no rclpy); :mod:`rover_bag.recorder` and
:mod:`rover_bag.player` convert to and from ``rclpy.qos.QoSProfile``.

Channel metadata ``offered_qos_profiles`` is a YAML *string* holding a sequence of::

    - history: keep_last          # rmw_qos_*_to_str names (version >= 9)
      depth: 10
      reliability: reliable
      durability: volatile
      deadline: {sec: 9223372036, nsec: 854775807}     # RMW_DURATION_INFINITE
      lifespan: {sec: ..., nsec: ...}
      liveliness: automatic
      liveliness_lease_duration: {sec: ..., nsec: ...}
      avoid_ros_namespace_conventions: false

Older bags (version <= 8) used the integer enum values; both are read.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping, Sequence

from . import strict_yaml

__all__ = [
    'INFINITE_NS',
    'QosError',
    'QosProfile',
    'qos_profiles_from_yaml',
    'qos_profiles_to_yaml',
]

INFINITE_NS = 9223372036854775807  # RMW_DURATION_INFINITE
MAX_QOS_BYTES = 64 * 1024  # one topic's offered profiles: about 400 bytes per publisher

_HISTORY = ('system_default', 'keep_last', 'keep_all', 'unknown')
_RELIABILITY = ('system_default', 'reliable', 'best_effort', 'unknown', 'best_available')
_DURABILITY = ('system_default', 'transient_local', 'volatile', 'unknown', 'best_available')
_LIVELINESS = ('system_default', 'automatic', '', 'manual_by_topic', 'unknown', 'best_available')


class QosError(Exception):
    """A serialised QoS profile cannot be parsed (one line, of bounded length)."""

    def __init__(self, message: object) -> None:
        super().__init__(strict_yaml.one_line(message))


@dataclass(frozen=True)
class QosProfile:
    """One offered QoS profile; enum policies as rmw string names, durations in ns."""

    history: str = 'keep_last'
    depth: int = 10
    reliability: str = 'reliable'
    durability: str = 'volatile'
    deadline_ns: int = 0
    lifespan_ns: int = 0
    liveliness: str = 'system_default'
    liveliness_lease_duration_ns: int = 0
    avoid_ros_namespace_conventions: bool = False

    def to_dict(self) -> dict[str, Any]:
        """Return the profile as the rosbag2 metadata mapping."""
        return {
            'history': self.history,
            'depth': self.depth,
            'reliability': self.reliability,
            'durability': self.durability,
            'deadline': _duration_to_dict(self.deadline_ns),
            'lifespan': _duration_to_dict(self.lifespan_ns),
            'liveliness': self.liveliness,
            'liveliness_lease_duration': _duration_to_dict(self.liveliness_lease_duration_ns),
            'avoid_ros_namespace_conventions': self.avoid_ros_namespace_conventions,
        }

    @classmethod
    def from_dict(cls, node: Mapping[str, Any]) -> QosProfile:
        """Return a profile from a rosbag2 metadata mapping."""
        try:
            return cls(
                history=_policy(node['history'], _HISTORY),
                depth=int(node['depth']),
                reliability=_policy(node['reliability'], _RELIABILITY),
                durability=_policy(node['durability'], _DURABILITY),
                deadline_ns=_duration_from_dict(node['deadline']),
                lifespan_ns=_duration_from_dict(node['lifespan']),
                liveliness=_policy(node['liveliness'], _LIVELINESS),
                liveliness_lease_duration_ns=_duration_from_dict(
                    node['liveliness_lease_duration']),
                avoid_ros_namespace_conventions=bool(node['avoid_ros_namespace_conventions']),
            )
        except (KeyError, TypeError, ValueError) as exc:
            raise QosError(f'malformed QoS profile {strict_yaml.brief(node)}: {exc}') from exc


def _duration_to_dict(ns: int) -> dict[str, int]:
    return {'sec': ns // 1_000_000_000, 'nsec': ns % 1_000_000_000}


def _duration_from_dict(node: Mapping[str, Any]) -> int:
    sec, nsec = int(node['sec']), int(node['nsec'])
    # Foxy-era "infinite" spellings of some RMWs, normalised as rosbag2 does.
    if (sec, nsec) in ((0x7FFFFFFF, 0xFFFFFFFF), (0x7FFFFFFF, 0x7FFFFFFF)):
        return INFINITE_NS
    return min(sec * 1_000_000_000 + nsec, INFINITE_NS)


def _policy(value: Any, names: Sequence[str]) -> str:
    if isinstance(value, bool):
        raise ValueError(f'bad policy value {value!r}')
    if isinstance(value, int):
        if 0 <= value < len(names) and names[value]:
            return names[value]
        raise ValueError(f'unknown policy value {value}')
    text = str(value)
    if text not in names:
        raise ValueError(f'unknown policy {text!r}')
    return text


def qos_profiles_to_yaml(profiles: Sequence[QosProfile]) -> str:
    """YAML text of the ``offered_qos_profiles`` channel metadata entry."""
    if not profiles:
        return '[]'
    return strict_yaml.dump([p.to_dict() for p in profiles], sort_keys=False,
                          default_flow_style=False).rstrip('\n')


def qos_profiles_from_yaml(text: str) -> tuple[QosProfile, ...]:
    """Return the profiles of an ``offered_qos_profiles`` YAML text."""
    if not text.strip():
        return ()
    try:
        node = strict_yaml.load(text, source='offered_qos_profiles', max_bytes=MAX_QOS_BYTES)
    except strict_yaml.StrictYamlError as exc:
        raise QosError(f'not valid QoS YAML: {exc}') from exc
    if node is None:
        return ()
    if not isinstance(node, list):
        raise QosError(f'offered_qos_profiles is not a YAML sequence: {text[:80]!r}')
    for item in node:
        if not isinstance(item, Mapping):
            raise QosError(f'offered_qos_profiles entry {strict_yaml.brief(item)} is not a '
                           f'mapping')
    return tuple(QosProfile.from_dict(item) for item in node)
