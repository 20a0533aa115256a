"""rosbag2-compatible MCAP bags without rosbag2: writer, reader, recovery, recorder and player.

Imports no rover package. Pure modules (no rclpy): :mod:`.schema`, :mod:`.qos`,
:mod:`.writer`, :mod:`.reader` (``decode`` imports rclpy lazily), :mod:`.recover` (the one
module that knows MCAP's record layout) and :mod:`.strict_yaml` (the strict YAML loader the
other rover packages use too). rclpy modules: :mod:`.recorder`, :mod:`.player`. The command
line: ``bag`` (``python -m rover_bag``: summary, ``info``, ``play``, ``record``).

Every name below is imported on first use, so ``import rover_bag.strict_yaml`` loads PyYAML
only, and the pure part stays importable without a ROS context.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    'BagError', 'BagInfo', 'BagMessage', 'BagReader', 'BagWriter', 'PlayOptions', 'PlayStats',
    'Player', 'PlayerError', 'QosError', 'QosProfile', 'Recorder', 'RecorderError',
    'RecorderOptions', 'SchemaError', 'StrictYamlError', 'TopicInfo', 'TopicSummary',
    'WriterError', 'WriterOptions', 'decode', 'get_message_class', 'message_definition',
    'open_bag', 'open_writer', 'type_hash',
]

_LAZY = {
    'QosError': 'qos', 'QosProfile': 'qos',
    'BagError': 'reader', 'BagInfo': 'reader', 'BagMessage': 'reader', 'BagReader': 'reader',
    'TopicSummary': 'reader', 'decode': 'reader', 'get_message_class': 'reader',
    'open_bag': 'reader',
    'SchemaError': 'schema', 'message_definition': 'schema', 'type_hash': 'schema',
    'StrictYamlError': 'strict_yaml',
    'BagWriter': 'writer', 'TopicInfo': 'writer', 'WriterError': 'writer',
    'WriterOptions': 'writer', 'open_writer': 'writer',
    'Recorder': 'recorder', 'RecorderError': 'recorder', 'RecorderOptions': 'recorder',
    'Player': 'player', 'PlayerError': 'player', 'PlayOptions': 'player',
    'PlayStats': 'player',
}


def __getattr__(name: str) -> Any:
    module = _LAZY.get(name)
    if module is None:
        raise AttributeError(f'module {__name__!r} has no attribute {name!r}')
    from importlib import import_module
    return getattr(import_module(f'{__name__}.{module}'), name)


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
