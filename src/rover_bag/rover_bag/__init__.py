"""rosbag2-compatible MCAP bags without rosbag2: writer, reader, recovery, recorder and player.

Imports no rover package. Pure modules (no rclpy): :mod:`.schema`, :mod:`.qos`,
:mod:`.writer`, :mod:`.reader` (``decode`` imports rclpy lazily), :mod:`.recover` (the one
module that knows MCAP's record layout) and :mod:`.strict_yaml` (the strict YAML loader the
other rover packages use too). rclpy modules: :mod:`.recorder`, :mod:`.player`. The command
line: ``bag`` (``python -m rover_bag``: summary, ``info``, ``play``, ``record``).

Log times. rosbag2 logs each message at its receive time: when it reached the recorder, on
the recorder's clock (its /clock with ``use_sim_time``). That is the default here too
(``RecorderOptions(log_time='receive')``, ``bag record``). A simulated graph's recorder lags
its /clock, though, so receive times put a step's messages steps before or after their
step, several steps at one time, and a replay's timing follows the recorder's load. The
``'stamp'`` policy (ours; ``--log-time stamp``) logs each message at its own time instead --
``header.stamp``, or a ``rosgraph_msgs/Clock``'s value -- kept monotone per bag (a late
message is logged at the newest time written; one without a stamp too). For a graph whose
messages carry their step's time, that is each message's step's sim time: the bag's order
is the graph's causal order, /clock tick k sits at the log time of step k's messages, and
the player (at equal log times the clock topic first, ours) replays tick k before step k's
data at exactly the recorded pace. Both kinds are ordinary rosbag2 bags (only the meaning of
a log time differs); ``publish_time`` is the writer's source timestamp in both.

Every name below is imported on first use, so ``import rover_bag.strict_yaml`` loads PyYAML
only, and the pure part stays importable without a ROS context.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    'BagError', 'BagInfo', 'BagMessage', 'BagReader', 'BagWriter', 'LOG_TIME_POLICIES',
    'PlayOptions', 'PlayStats',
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
    'WriterOptions': 'writer', 'open_writer': 'bag_dir',
    'Recorder': 'recorder', 'RecorderError': 'recorder', 'RecorderOptions': 'recorder',
    'LOG_TIME_POLICIES': 'recorder',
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
