"""A strict, bounded YAML loader and one-line error text (pure; imports only PyYAML).

For every YAML file a user or another program hands over: bag ``metadata.yaml``, QoS
profiles, scenario, params and profiles files. It is PyYAML's safe loader (plain data only:
unknown tags such as ``!!python/object`` are refused) that also refuses

* anchors and aliases (``&a`` / ``*a``): "billion laughs" documents cannot expand, and a
  value is always as large as its text;
* merge keys (``<<``), which exist to copy aliased mappings;
* duplicate mapping keys (PyYAML keeps the last one silently);
* nesting deeper than :data:`MAX_DEPTH`, and documents larger than ``max_bytes``
  (:data:`MAX_DOCUMENT_BYTES` by default) before parsing them.

Every refusal is a :class:`StrictYamlError` of one line, ``source:line:column: problem``.
:func:`dump` writes what :func:`load` reads back (never an anchor, even for an object
that occurs twice).
:func:`one_line` and :func:`brief` bound any text that a file's content can reach (an error
message), so no message is longer than :data:`MAX_MESSAGE_CHARS`.
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml
from yaml.constructor import ConstructorError
from yaml.nodes import MappingNode, Node

__all__ = [
    'MAX_DEPTH',
    'MAX_DOCUMENT_BYTES',
    'MAX_MESSAGE_CHARS',
    'StrictYamlError',
    'brief',
    'dump',
    'load',
    'load_file',
    'one_line',
]

MAX_DOCUMENT_BYTES = 8 * 1024 * 1024  # a scenario of 100 000 landmarks is about 3 MiB
MAX_DEPTH = 64                        # nesting levels (our files use at most 5)
MAX_MESSAGE_CHARS = 300               # an error message, on one line


def one_line(text: object, limit: int = MAX_MESSAGE_CHARS) -> str:
    """Return ``text`` on one line (whitespace runs folded) and at most ``limit`` characters.

    Only the first ``8 * limit`` characters are looked at, so a huge text costs little.
    """
    raw = str(text)
    cut = len(raw) > 8 * limit
    flat = ' '.join(raw[:8 * limit].split())
    if len(flat) > limit or cut:
        keep = max(limit - 5, 0)
        return flat[:keep] + ' ...' if limit > 5 else flat[:limit]
    return flat


def brief(value: object, limit: int = 80) -> str:
    """Return a bounded ``repr`` of a value for an error message (one line, ``limit`` chars).

    Large sequences and mappings are summarised by their first items, not rendered whole.
    """
    if isinstance(value, (list, tuple)) and len(value) > 8:
        head = ', '.join(repr(v)[:limit] for v in value[:3])
        return one_line(f'[{head}, ... ({len(value)} items)]', limit)
    if isinstance(value, dict) and len(value) > 8:
        head = ', '.join(f'{k!r}: ...' for k in list(value)[:3])
        return one_line(f'{{{head}, ... ({len(value)} keys)}}', limit)
    if isinstance(value, (str, bytes)) and len(value) > 4 * limit:
        value = value[:4 * limit]
    return one_line(repr(value), limit)


class StrictYamlError(ValueError):
    """A YAML document is refused: ``source[:line:column]: problem``, one bounded line."""

    def __init__(self, source: str, problem: str, line: int | None = None,
                 column: int | None = None) -> None:
        self.source = source
        self.problem = one_line(problem)
        self.line = line  # 1-based, None when unknown
        self.column = column
        where = source if line is None else f'{source}:{line}:{column}'
        super().__init__(one_line(f'{where}: {self.problem}'))


class _StrictLoader(yaml.SafeLoader):
    """SafeLoader without anchors, aliases, merge keys, duplicate keys or deep nesting."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent):
            raise ConstructorError(None, None, f'alias *{event.anchor} is not allowed '
                                   f'(anchors and aliases are refused)', event.start_mark)
        anchor = getattr(event, 'anchor', None)
        if anchor is not None:
            raise ConstructorError(None, None, f'anchor &{anchor} is not allowed '
                                   f'(anchors and aliases are refused)', event.start_mark)
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise ConstructorError(None, None, f'nested deeper than {MAX_DEPTH} levels',
                                       event.start_mark)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1

    def construct_mapping(self, node: MappingNode, deep: bool = False) -> dict[Any, Any]:
        if isinstance(node, MappingNode):
            seen: dict[Any, Any] = {}
            for key_node, _ in node.value:
                if key_node.tag == 'tag:yaml.org,2002:merge':
                    raise ConstructorError(None, None, 'merge keys (<<) are not allowed',
                                           key_node.start_mark)
                key = self.construct_object(key_node, deep=deep)
                try:
                    first = seen.get(key)
                except TypeError:  # unhashable: SafeConstructor refuses it below
                    continue
                if first is not None:
                    raise ConstructorError(
                        None, None, f'duplicate key {brief(key, 60)} (first at line '
                        f'{first.line + 1})', key_node.start_mark)
                seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)


def load(text: str | bytes, *, source: str = '<yaml>', max_bytes: int | None = None) -> Any:
    """Parse one YAML document strictly (see the module docstring); None for an empty one.

    ``max_bytes``: the size limit (default :data:`MAX_DOCUMENT_BYTES`), checked first.
    """
    if max_bytes is None:
        max_bytes = MAX_DOCUMENT_BYTES
    if isinstance(text, str):  # its UTF-8 size, measured only when it can be within the limit
        size = len(text) if len(text) > max_bytes else len(text.encode('utf-8'))
    else:
        size = len(text)
    if size > max_bytes:
        raise StrictYamlError(source, f'document of {size} bytes is over the limit of '
                              f'{max_bytes} bytes')
    if isinstance(text, bytes):
        try:
            text = text.decode('utf-8')
        except UnicodeDecodeError as exc:
            raise StrictYamlError(source, f'not UTF-8 text (bad byte at offset {exc.start})'
                                  ) from exc
    loader = _StrictLoader(text)
    try:
        return loader.get_single_data()
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        problem = str(exc.problem or exc.context or 'syntax error')
        if exc.context and exc.problem and problem.startswith('but '):
            problem = f'{exc.context}, {problem}'  # 'expected a single document ..., but ...'
        if mark is None:
            raise StrictYamlError(source, problem) from exc
        raise StrictYamlError(source, problem, mark.line + 1, mark.column + 1) from exc
    except yaml.YAMLError as exc:
        raise StrictYamlError(source, str(exc)) from exc
    except RecursionError as exc:
        raise StrictYamlError(source, 'nested too deeply') from exc
    finally:
        loader.dispose()


def load_file(path: str | os.PathLike[str], *, max_bytes: int | None = None) -> Any:
    """Read and parse a YAML file strictly; reads at most ``max_bytes + 1`` bytes of it.

    OSError (missing, unreadable) propagates for the caller to word; every problem with the
    content is a :class:`StrictYamlError` naming the file.
    """
    if max_bytes is None:
        max_bytes = MAX_DOCUMENT_BYTES
    p = Path(path)
    too_big = StrictYamlError(str(p), f'file is over the limit of {max_bytes} bytes')
    with open(p, 'rb') as f:
        stated = os.fstat(f.fileno()).st_size
        if stated > max_bytes:
            raise too_big
        step = max(stated + 1, 1 << 16)
        pieces, size = [], 0
        while size <= max_bytes:  # in pieces: a file that grows (or a pipe) is bounded too
            piece = f.read(min(max_bytes + 1 - size, step))
            if not piece:
                break
            pieces.append(piece)
            size += len(piece)
    if size > max_bytes:
        raise too_big
    return load(b''.join(pieces), source=str(p), max_bytes=max_bytes)


class _NoAliasDumper(yaml.SafeDumper):
    """SafeDumper that writes a repeated object out again instead of as an alias."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


def dump(data: Any, **kwargs: Any) -> str:
    """Return ``data`` as YAML that :func:`load` accepts (``yaml.safe_dump`` without aliases).

    ``kwargs`` are ``yaml.dump``'s (``sort_keys``, ``default_flow_style``...).
    """
    return yaml.dump(data, Dumper=_NoAliasDumper, **kwargs)
