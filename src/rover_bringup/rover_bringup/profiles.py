"""Named parameter profiles (``config/profiles.yaml``) and layered ``--set`` overrides (no rclpy).

A profile is a set of ``node.param`` overrides on top of the params file; the paper's printed
choices are kept selectable this way (README, "Paper values and our choices").
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Sequence

from rover_bag import strict_yaml
from rover_bringup.config import RunError, default_config_path, parse_overrides


def load_profiles(path: str | Path | None = None) -> dict[str, dict[str, dict[str, Any]]]:
    """{name: {node: {param: value}}} from the profiles file; RunError names the file."""
    p = Path(path) if path else default_config_path('profiles.yaml')
    try:
        doc = strict_yaml.load_file(p) or {}
    except OSError as exc:
        raise RunError(f'cannot read profiles file {p}: {exc.strerror}') from exc
    except strict_yaml.StrictYamlError as exc:
        where = '' if exc.line is None else f':{exc.line}:{exc.column}'
        raise RunError(f'{p}{where}: not valid YAML ({exc.problem})') from exc
    if not isinstance(doc, Mapping) or not all(isinstance(v, Mapping) for v in doc.values()):
        raise RunError(f'profiles file {p} must map names to {{node: {{param: value}}}}')
    return {str(k): {str(n): dict(v) for n, v in (body or {}).items()} for k, body in doc.items()}


def merge_overrides(*layers: Mapping[str, Mapping[str, Any]]) -> dict[str, dict[str, Any]]:
    """Later layers win, parameter by parameter."""
    out: dict[str, dict[str, Any]] = {}
    for layer in layers:
        for node, params in layer.items():
            out.setdefault(node, {}).update(params)
    return out


def overrides_from_args(profiles: Sequence[str], sets: Sequence[str]) -> dict[str, dict[str, Any]]:
    """``--profile`` names (in order), then ``--set node.param=value`` items on top."""
    layers = []
    if profiles:
        known = load_profiles()
        for name in profiles:
            if name not in known:
                raise RunError(f'unknown profile {name!r}; known: {sorted(known)}')
            layers.append(known[name])
    return merge_overrides(*layers, parse_overrides(sets))
