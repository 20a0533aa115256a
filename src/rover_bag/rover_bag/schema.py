"""ROS 2 message definitions and type hashes, as rosbag2 stores them in MCAP.

Pure module (no rclpy): everything is read from the installed interface files,
``share/<pkg>/msg/<Type>.msg`` and ``share/<pkg>/msg/<Type>.json``, located with
``ament_index_python``.

The schema text follows rosbag2's ``LocalMessageDefinitionSource`` (Jazzy): the
root ``.msg`` file verbatim (comments kept), then for every dependency, each only
once, depth first in sorted order, a newline, a line of 80 ``=``, a line
``MSG: pkg/Type`` (the name as written in the referencing file, package added if
it was omitted) and that file's text.
"""

from __future__ import annotations

import json
import re
from functools import lru_cache
from pathlib import Path

from ament_index_python.packages import PackageNotFoundError, get_package_share_directory

__all__ = [
    'SCHEMA_ENCODING',
    'SchemaError',
    'message_definition',
    'normalize_type_name',
    'split_type_name',
    'type_hash',
]

SCHEMA_ENCODING = 'ros2msg'
DELIMITER = '=' * 80 + '\n'
_MAX_DEPTH = 50

_TYPE_RE = re.compile(r'^([A-Za-z0-9_]+)/(?:msg/)?([A-Za-z0-9_]+)$')
# Same field-type pattern rosbag2 uses: a type token at the start of a line.
_FIELD_TYPE_RE = re.compile(r'(?:^|\n)\s*([a-zA-Z0-9_/]+)(?:\[[^\]]*\])?\s+')
_PRIMITIVES = frozenset({
    'bool', 'byte', 'char', 'float32', 'float64', 'int8', 'uint8', 'int16', 'uint16',
    'int32', 'uint32', 'int64', 'uint64', 'string', 'wstring',
})


class SchemaError(Exception):
    """A message type name is malformed or its interface files are not installed."""


def split_type_name(type_name: str) -> tuple[str, str]:
    """Return ``(package, Type)`` for ``pkg/msg/Type`` or ``pkg/Type``."""
    match = _TYPE_RE.match(type_name)
    if match is None:
        raise SchemaError(
            f'message type {type_name!r} is not of the form "pkg/msg/Type"')
    return match.group(1), match.group(2)


def normalize_type_name(type_name: str) -> str:
    """``pkg/Type`` or ``pkg/msg/Type`` -> ``pkg/msg/Type``."""
    package, name = split_type_name(type_name)
    return f'{package}/msg/{name}'


def _interface_file(type_name: str, suffix: str) -> Path:
    package, name = split_type_name(type_name)
    try:
        share = Path(get_package_share_directory(package))
    except (PackageNotFoundError, ValueError) as exc:
        raise SchemaError(
            f'package {package!r} of message type {type_name!r} is not installed '
            f'(not found on AMENT_PREFIX_PATH)') from exc
    return share / 'msg' / f'{name}{suffix}'


@lru_cache(maxsize=None)
def _msg_text(type_name: str) -> str:
    path = _interface_file(type_name, '.msg')
    try:
        return path.read_text(encoding='utf-8')
    except OSError as exc:
        raise SchemaError(f'no .msg definition for {type_name!r} at {path}: {exc}') from exc


def _dependencies(text: str, package: str) -> list[str]:
    deps: set[str] = set()
    for match in _FIELD_TYPE_RE.finditer(text):
        field_type = match.group(1)
        if field_type in _PRIMITIVES:
            continue
        deps.add(field_type if '/' in field_type else f'{package}/{field_type}')
    return sorted(deps)


@lru_cache(maxsize=None)
def message_definition(type_name: str) -> str:
    """Full ``ros2msg`` definition text of ``type_name`` including dependencies."""
    seen: set[str] = set()

    def append(name: str, depth: int) -> str:
        if depth <= 0:
            raise SchemaError(f'reached max recursion depth resolving {type_name!r}')
        package, _ = split_type_name(name)
        text = _msg_text(normalize_type_name(name))
        out = text
        for dep in _dependencies(text, package):
            key = normalize_type_name(dep)
            if key in seen:
                continue
            seen.add(key)
            out += '\n' + DELIMITER + f'MSG: {dep}\n' + append(dep, depth - 1)
        return out

    return append(normalize_type_name(type_name), _MAX_DEPTH)


@lru_cache(maxsize=None)
def type_hash(type_name: str) -> str:
    """``RIHS01_<sha256 hex>`` of ``type_name`` from its installed type-description JSON.

    This is the same value rmw reports for an endpoint (``TopicEndpointInfo.topic_type_hash``),
    generated at build time by ``rosidl_generator_type_description``. Returns ``''`` when
    the JSON is not installed (rosbag2 then also stores an empty hash).
    """
    full = normalize_type_name(type_name)
    try:
        path = _interface_file(full, '.json')
        doc = json.loads(path.read_text(encoding='utf-8'))
    except (SchemaError, OSError, ValueError):
        return ''
    for entry in doc.get('type_hashes', []):
        if entry.get('type_name') == full:
            value = entry.get('hash_string', '')
            return value if isinstance(value, str) else ''
    return ''
