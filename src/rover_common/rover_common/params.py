"""Parameter specifications shared by the ROS nodes and the headless runner.

Pure core: no rclpy. Each node module lists its parameters once as ``ParamSpec`` values;
the node declares them as ROS parameters (with the description), and the headless runner
resolves the same names from the same params YAML, so both build identical cores.
"""
from __future__ import annotations

import array
import contextlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterator, Mapping, Sequence

from rover_bag import strict_yaml
from rover_bag.strict_yaml import brief, one_line


class ParamError(ValueError):
    """A parameter value or params file is invalid (one line, of bounded length)."""

    def __init__(self, message: object) -> None:
        super().__init__(one_line(message))


@dataclass(frozen=True, kw_only=True)
class ParamSpec:
    """One declared node parameter: its name, default, meaning and source (paper or ours)."""

    name: str
    default: Any                # bool, int, float, str or list[float]
    description: str
    source: str = 'ours'        # 'paper' (a value printed in the paper) or 'ours'


def _coerce(spec: ParamSpec, value: Any) -> Any:
    d = spec.default
    if isinstance(d, bool):
        if not isinstance(value, bool):
            raise ParamError(f'{spec.name} must be a bool, got {brief(value)}')
        return value
    if isinstance(d, int):
        if isinstance(value, bool) or not isinstance(value, int):
            raise ParamError(f'{spec.name} must be an integer, got {brief(value)}')
        return value
    if isinstance(d, float):
        if isinstance(value, bool) or not isinstance(value, (int, float)):
            raise ParamError(f'{spec.name} must be a number, got {brief(value)}')
        if not math.isfinite(float(value)):
            raise ParamError(f'{spec.name} must be finite, got {brief(value)}')
        return float(value)
    if isinstance(d, str):
        if not isinstance(value, str):
            raise ParamError(f'{spec.name} must be a string, got {brief(value)}')
        return value
    if isinstance(d, (list, tuple)):
        # the parameter service hands double arrays over as array.array('d')
        if not isinstance(value, (list, tuple, array.array)):
            raise ParamError(f'{spec.name} must be a list, got {brief(value)}')
        out = []
        for v in value:
            if isinstance(v, bool) or not isinstance(v, (int, float)):
                raise ParamError(f'{spec.name} must be a list of numbers, got {brief(value)}')
            if not math.isfinite(float(v)):
                raise ParamError(f'{spec.name} must contain finite numbers, got {brief(value)}')
            out.append(float(v))
        return out
    raise ParamError(f'{spec.name}: unsupported default type {type(d).__name__}')


def resolve(specs: Sequence[ParamSpec], values: Mapping[str, Any], *,
            strict: bool = True) -> dict[str, Any]:
    """Defaults overlaid with ``values`` (type-checked); unknown names raise when ``strict``."""
    by_name = {s.name: s for s in specs}
    out = {s.name: (list(s.default) if isinstance(s.default, (list, tuple)) else s.default)
           for s in specs}
    for key, value in values.items():
        if key not in by_name:
            if strict:
                raise ParamError(f'unknown parameter {brief(key)}; known: {sorted(by_name)}')
            continue
        out[key] = _coerce(by_name[key], value)
    return out


def check_values(specs: Sequence[ParamSpec], values: Mapping[str, Any],
                 error: type[ValueError], *, nonnegative_ints: tuple[str, ...] = ()) -> None:
    """Raise ``error`` for a list of the wrong length or a negative integer.

    A list parameter must have its default's length; the parameters ``nonnegative_ints``
    must be >= 0. These are the checks a core config cannot make by parameter name.
    """
    for s in specs:
        if isinstance(s.default, (list, tuple)) and len(values[s.name]) != len(s.default):
            raise error(f'{s.name} needs {len(s.default)} numbers, got {len(values[s.name])}')
    for name in nonnegative_ints:
        if values[name] < 0:
            raise error(f'{name} must be an integer >= 0, got {brief(values[name])}')


def read_yaml(path: str | Path, error: type[ValueError], what: str) -> Any:
    """Parse a YAML file strictly; every problem raises ``error`` naming the file, on one line.

    The loader is :mod:`rover_bag.strict_yaml`: plain data only, no anchors or aliases, no
    duplicate keys, at most ``strict_yaml.MAX_DOCUMENT_BYTES``. Problems with the content
    read ``file:line:col: <what> is not valid YAML: problem`` (1-based, like a compiler).
    """
    return parse_yaml(read_yaml_bytes(path, error, what), path, error, what)


def read_yaml_bytes(path: str | Path, error: type[ValueError], what: str) -> bytes:
    """Return a YAML file's bytes (size-bounded); problems raise ``error`` as :func:`read_yaml`."""
    with _worded(Path(path), error, what):
        return strict_yaml.read_file(path)


def parse_yaml(content: bytes, path: str | Path, error: type[ValueError], what: str) -> Any:
    """Parse the bytes of a YAML file (:func:`read_yaml_bytes`) strictly, as :func:`read_yaml`."""
    p = Path(path)
    with _worded(p, error, what):
        return strict_yaml.load(content, source=str(p))


@contextlib.contextmanager
def _worded(p: Path, error: type[ValueError], what: str) -> Iterator[None]:
    try:
        yield
    except strict_yaml.StrictYamlError as exc:
        if exc.problem.startswith('not UTF-8'):
            raise error(f'{p}: {what} is {exc.problem}') from exc
        where = p if exc.line is None else f'{p}:{exc.line}:{exc.column}'
        raise error(f'{where}: {what} is not valid YAML: {exc.problem}') from exc
    except OSError as exc:
        raise error(f'cannot read {what} {p}: {exc.strerror or exc}') from exc


def load_params_file(path: str | Path) -> dict[str, dict[str, Any]]:
    """Read a ROS 2 params YAML (``<node>: ros__parameters: {...}``, ``/**`` wildcard merged).

    Returns ``{node_name: {param: value}}`` with the wildcard section folded into every
    node section (node values win) and kept under ``'/**'``.
    """
    p = Path(path)
    doc = read_yaml(p, ParamError, 'params file')
    if not isinstance(doc, Mapping):
        raise ParamError(f'params file {p} must be a mapping of node names')
    sections: dict[str, dict[str, Any]] = {}
    for node, body in doc.items():
        if not isinstance(body, Mapping) or 'ros__parameters' not in body:
            raise ParamError(f'{p}: section {brief(node)} needs a "ros__parameters:" mapping')
        params = body['ros__parameters'] or {}
        if not isinstance(params, Mapping):
            raise ParamError(f'{p}: {node}.ros__parameters must be a mapping')
        sections[str(node).lstrip('/')] = dict(params)
    wildcard = sections.pop('**', {})
    merged = {node: {**wildcard, **params} for node, params in sections.items()}
    merged['/**'] = dict(wildcard)
    return merged


def node_params(params: Mapping[str, Mapping[str, Any]], node: str) -> dict[str, Any]:
    """Return the parameters a node would receive from the file (wildcard + its own section)."""
    return dict(params.get(node, params.get('/**', {})))


def defaults_used(params: Mapping[str, Mapping[str, Any]],
                  specs_by_node: Mapping[str, Sequence[ParamSpec]],
                  skip: frozenset[str] = frozenset({'scenario_file'})) -> list[str]:
    """Return ``node.name=default`` for each parameter left to its ParamSpec default.

    These are the parameters the params file leaves out (the README's parameter table
    documents them); a run prints these.
    """
    out = []
    for node, specs in specs_by_node.items():
        section = node_params(params, node)
        out += [f'{node}.{s.name}={s.default!r}' for s in specs
                if s.name not in section and s.name not in skip]
    return out
