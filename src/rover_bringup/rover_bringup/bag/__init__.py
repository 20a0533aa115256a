"""rosbag2-compatible MCAP bags without rosbag2: writer, reader, recorder and player.

Pure modules (no rclpy): :mod:`.schema`, :mod:`.qos`, :mod:`.writer`, :mod:`.reader`
(``decode`` imports rclpy lazily). rclpy modules: :mod:`.recorder`, :mod:`.player`
(imported lazily here so the pure part stays importable without a ROS context).
"""

from __future__ import annotations

from typing import Any

from .qos import QosError, QosProfile
from .reader import (BagError, BagInfo, BagMessage, BagReader, TopicSummary, decode,
                     get_message_class, open_bag)
from .schema import SchemaError, message_definition, type_hash
from .writer import BagWriter, TopicInfo, WriterError, WriterOptions

__all__ = [
    'BagError', 'BagInfo', 'BagMessage', 'BagReader', 'BagWriter', 'PlayOptions', 'PlayStats',
    'Player', 'PlayerError', 'QosError', 'QosProfile', 'Recorder', 'RecorderError',
    'RecorderOptions', 'SchemaError', 'TopicInfo', 'TopicSummary', 'WriterError',
    'WriterOptions', 'decode', 'get_message_class', 'message_definition', 'open_bag',
    'type_hash',
]

_LAZY = {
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
