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

Two parsers, one behaviour. With libyaml (:data:`HAVE_LIBYAML`, PyYAML's C extension) a
document is read in two C passes: the first walks libyaml's events only (no node is
built) and refuses anchors, aliases, deep nesting and a second document where the pure
composer would, with the same words and positions; the second composes it in C (no alias
can be left to share nodes) and constructs it with the same Python constructor and
resolver as the pure loader, which also refuses duplicate keys, merge keys and unknown
tags. The pure-Python loader reads what libyaml would read or word otherwise: a document
with a syntax error (libyaml's words differ), a tab or an inner byte-order mark, an
explicit tag, a ``?`` in a flow scalar; it is also the whole loader without libyaml. Both
give the same data or the same error (test_strict_yaml_parsers). A 10 000-landmark
scenario loads 8 times faster with libyaml (``bench/bench_yaml.py``).
"""

from __future__ import annotations

import os
from pathlib import Path
from typing import Any

import yaml
from yaml.composer import ComposerError
from yaml.constructor import ConstructorError
from yaml.events import (AliasEvent, DocumentEndEvent, MappingEndEvent, MappingStartEvent,
                         ScalarEvent, SequenceEndEvent, SequenceStartEvent, StreamEndEvent)
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode
from yaml.parser import ParserError
from yaml.reader import ReaderError
from yaml.scanner import ScannerError

try:  # PyYAML's libyaml binding (yaml.__with_libyaml__)
    from yaml.cyaml import CParser, CSafeLoader
except ImportError:  # pragma: no cover - a PyYAML built without libyaml
    CParser = CSafeLoader = None

__all__ = [
    'HAVE_LIBYAML',
    'MAX_DEPTH',
    'MAX_DOCUMENT_BYTES',
    'MAX_MESSAGE_CHARS',
    'StrictYamlError',
    'brief',
    'dump',
    'load',
    'load_file',
    'one_line',
    'read_file',
]

MAX_DOCUMENT_BYTES = 8 * 1024 * 1024  # a scenario of 100 000 landmarks is about 3 MiB
MAX_DEPTH = 64                        # nesting levels (our files use at most 5)
MAX_MESSAGE_CHARS = 300               # an error message, on one line
# Parse with libyaml (read at each load: a test sets it False to run the pure-Python loader).
HAVE_LIBYAML = bool(getattr(yaml, '__with_libyaml__', False)) and CParser is not None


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


def _refusal(what: str, event: Any) -> ConstructorError:
    return ConstructorError(None, None, what, event.start_mark)


def _anchor(anchor: str) -> str:
    return f'anchor &{anchor} is not allowed (anchors and aliases are refused)'


def _alias(anchor: str) -> str:
    return f'alias *{anchor} is not allowed (anchors and aliases are refused)'


_DEEP = f'nested deeper than {MAX_DEPTH} levels'
_TAG = 'tag:yaml.org,2002:'


class _StrictConstructor:
    """Constructor mixin: refuse merge keys and duplicate keys (first line named).

    A tagged value that cannot be built (``!!int abc``) is a YAML error at its node too
    (PyYAML lets a ValueError, KeyError... out).
    """

    def construct_object(self, node: Node, deep: bool = False) -> Any:
        try:
            return super().construct_object(node, deep=deep)  # type: ignore[misc]
        except (ArithmeticError, AttributeError, LookupError, TypeError, ValueError) as exc:
            tag = node.tag.replace(_TAG, '!!')
            text = brief(node.value, 60) if isinstance(node, ScalarNode) else 'node'
            detail = f' ({exc})' if isinstance(exc, (ArithmeticError, ValueError)) else ''
            raise ConstructorError(None, None, f'bad {tag} value {text}{detail}',
                                   node.start_mark) from exc

    def construct_mapping(self, node: MappingNode, deep: bool = False) -> dict[Any, Any]:
        if isinstance(node, MappingNode):
            seen: dict[Any, Any] = {}
            for key_node, _ in node.value:
                if key_node.tag == 'tag:yaml.org,2002:merge':
                    raise ConstructorError(None, None, 'merge keys (<<) are not allowed',
                                           key_node.start_mark)
                key = self.construct_object(key_node, deep=deep)  # type: ignore[attr-defined]
                try:
                    first = seen.get(key)
                except TypeError:  # unhashable: SafeConstructor refuses it below
                    continue
                if first is not None:
                    raise ConstructorError(
                        None, None, f'duplicate key {brief(key, 60)} (first at line '
                        f'{first.line + 1})', key_node.start_mark)
                seen[key] = key_node.start_mark
        return super().construct_mapping(node, deep=deep)  # type: ignore[misc]


class _StrictLoader(_StrictConstructor, yaml.SafeLoader):
    """Pure-Python SafeLoader without anchors, aliases, merge or duplicate keys, deep nesting."""

    def __init__(self, stream: str) -> None:
        super().__init__(stream)
        self._depth = 0

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        event = self.peek_event()
        if isinstance(event, yaml.AliasEvent):
            raise _refusal(_alias(event.anchor), event)
        anchor = getattr(event, 'anchor', None)
        if anchor is not None:
            raise _refusal(_anchor(anchor), event)
        self._depth += 1
        try:
            if self._depth > MAX_DEPTH:
                raise _refusal(_DEEP, event)
            return super().compose_node(parent, index)
        finally:
            self._depth -= 1


class _Unusual(Exception):
    """A node :meth:`_FastLoader.build` leaves to PyYAML's constructor."""


if CSafeLoader is not None:
    class _FastLoader(_StrictConstructor, CSafeLoader):  # type: ignore[misc, valid-type]
        """libyaml's parser and composer, the pure loader's constructor and resolver.

        The tree (an alias-free one: see :func:`_refuse_expansions`) is first built by
        :meth:`build`, a plain recursion for the usual nodes; any other node (a tag other
        than str, int, float, bool, null, seq or map, a collection key, a repeated key)
        hands the whole tree to PyYAML's constructor, which builds or refuses it exactly as
        the pure loader does.
        """

        def get_single_data(self) -> Any:
            node = self.get_single_node()
            if node is None:
                return None
            self._scalars = {_TAG + 'str': self.construct_yaml_str,
                             _TAG + 'int': self.construct_yaml_int,
                             _TAG + 'float': self.construct_yaml_float,
                             _TAG + 'bool': self.construct_yaml_bool,
                             _TAG + 'null': self.construct_yaml_null}
            try:
                return self.build(node)
            except _Unusual:
                return self.construct_document(node)

        def build(self, node: Node) -> Any:
            """Return a node's data as SafeConstructor would; :class:`_Unusual` if unsure."""
            kind = type(node)
            if kind is ScalarNode:
                scalar = self._scalars.get(node.tag)
                if scalar is None:
                    raise _Unusual
                try:
                    return scalar(node)  # SafeConstructor's own function for the tag
                except Exception:  # noqa: BLE001 - the constructor words it
                    raise _Unusual from None
            if kind is SequenceNode and node.tag == _TAG + 'seq':
                return [self.build(item) for item in node.value]
            if kind is MappingNode and node.tag == _TAG + 'map':
                data: dict[Any, Any] = {}
                for key_node, value_node in node.value:
                    if type(key_node) is not ScalarNode:
                        raise _Unusual
                    key = self.build(key_node)
                    if key in data:
                        raise _Unusual  # the constructor words the duplicate key
                    data[key] = self.build(value_node)
                return data
            raise _Unusual


class _PurePath(Exception):
    """A document where libyaml and PyYAML may read differently: the pure loader reads it."""


def _refuse_expansions(text: str) -> None:
    """First libyaml pass, events only: refuse what the pure composer refuses, as it does.

    Anchors, aliases and nesting deeper than :data:`MAX_DEPTH` (a node's depth counts
    itself, so a scalar in 64 nested lists is too deep), in document order, then a second
    document. Nothing is built, so a "billion laughs" document costs its text only.
    :class:`_PurePath` where libyaml (0.2.5) reads what PyYAML refuses or reads otherwise:
    an explicit tag (``!!str 5``: rare in data files), a plain scalar with ``?`` in a flow
    collection.
    """
    parser = CParser(text)
    try:
        parser.get_event()  # stream start
        if parser.check_event(StreamEndEvent):
            return
        parser.get_event()  # document start
        root = None
        opened: list[bool] = []  # the open collections: flow style or not
        flow = 0  # how many of them are flow collections
        while True:
            event = parser.get_event()
            kind = type(event)
            if kind is ScalarEvent or kind is SequenceStartEvent or kind is MappingStartEvent:
                if event.anchor is not None:
                    raise _refusal(_anchor(event.anchor), event)
                if len(opened) >= MAX_DEPTH:
                    raise _refusal(_DEEP, event)
                if event.tag is not None:  # libyaml reads some tags otherwise (!~!, ! and ,)
                    raise _PurePath
                if kind is ScalarEvent:
                    if flow and not event.style and '?' in event.value:  # plain: style ''
                        raise _PurePath
                else:
                    opened.append(bool(event.flow_style))
                    flow += opened[-1]
                if root is None:
                    root = event
            elif kind is SequenceEndEvent or kind is MappingEndEvent:
                flow -= opened.pop()
            elif kind is AliasEvent:
                raise _refusal(_alias(event.anchor), event)
            elif kind is DocumentEndEvent:
                break
            elif event is None or kind is StreamEndEvent:  # not from libyaml 0.2.5: be safe
                raise _PurePath
        if not parser.check_event(StreamEndEvent):
            event = parser.get_event()
            raise ComposerError('expected a single document in the stream',
                                None if root is None else root.start_mark,
                                'but found another document', event.start_mark)
    finally:
        parser.dispose()


def _single_data(loader: Any) -> Any:
    try:
        return loader.get_single_data()
    finally:
        loader.dispose()


def _parse(text: str) -> Any:
    """Return the document's data or raise PyYAML's error (see the module docstring)."""
    # libyaml allows a tab in a plain scalar, and a byte-order mark inside the text
    if HAVE_LIBYAML and '\t' not in text and text.find('\ufeff', 1) < 0:
        try:
            _refuse_expansions(text)
            return _single_data(_FastLoader(text))
        except (ReaderError, ScannerError, ParserError, _PurePath):
            pass  # libyaml's syntax error: the pure loader words it (and is the reference)
    return _single_data(_StrictLoader(text))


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
    try:
        return _parse(text)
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


def read_file(path: str | os.PathLike[str], *, max_bytes: int | None = None) -> bytes:
    """Return a file's bytes, reading at most ``max_bytes + 1`` of them (a size-bounded read).

    OSError (missing, unreadable) propagates; a file over ``max_bytes``
    (:data:`MAX_DOCUMENT_BYTES` by default) is a :class:`StrictYamlError` naming it.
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
    return b''.join(pieces)


def load_file(path: str | os.PathLike[str], *, max_bytes: int | None = None) -> Any:
    """Read and parse a YAML file strictly; reads at most ``max_bytes + 1`` bytes of it.

    OSError (missing, unreadable) propagates for the caller to word; every problem with the
    content is a :class:`StrictYamlError` naming the file.
    """
    if max_bytes is None:
        max_bytes = MAX_DOCUMENT_BYTES
    return load(read_file(path, max_bytes=max_bytes), source=str(Path(path)),
                max_bytes=max_bytes)


class _NoAliasDumper(yaml.SafeDumper):
    """SafeDumper that writes a repeated object out again instead of as an alias."""

    def ignore_aliases(self, data: Any) -> bool:
        return True


def dump(data: Any, **kwargs: Any) -> str:
    """Return ``data`` as YAML that :func:`load` accepts (``yaml.safe_dump`` without aliases).

    ``kwargs`` are ``yaml.dump``'s (``sort_keys``, ``default_flow_style``...).
    """
    return yaml.dump(data, Dumper=_NoAliasDumper, **kwargs)
