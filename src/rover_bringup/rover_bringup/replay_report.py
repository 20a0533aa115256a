"""What an offline replay found: per output topic, recorded against replayed (pure: no rclpy).

:func:`compare_messages` flattens two messages field by field (indices generalised to
``[*]``) and gives the max abs difference per field (inf = a mismatch of strings, lengths or
NaN-ness); :func:`compare_topic` matches the recorded and replayed messages of one topic by
header stamp into a :class:`TopicComparison`; :class:`ReplayReport` is the whole verdict.
"""
from __future__ import annotations

import math
import re
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

__all__ = ['ReplayReport', 'TopicComparison', 'compare_messages', 'compare_topic']


@dataclass
class TopicComparison:
    """One output topic: recorded and replayed messages matched by stamp."""

    topic: str
    recorded: int = 0          # recorded messages expected (stamp within the recorded inputs)
    replayed: int = 0          # messages the node published
    compared: int = 0          # stamps present on both sides
    missing: int = 0           # recorded, not reproduced
    extra: int = 0             # reproduced, not recorded
    beyond_inputs: int = 0     # recorded messages stamped after the last recorded input (ignored)
    max_abs_diff: float = 0.0
    worst_field: str | None = None
    worst_stamp_s: float | None = None
    field_max: dict[str, float] = field(default_factory=dict)   # fields whose max diff > 0

    def identical(self, tolerance: float) -> bool:
        """Every recorded message reproduced, none extra, within ``tolerance``."""
        return (self.compared > 0 and self.missing == 0 and self.extra == 0
                and self.max_abs_diff <= tolerance)


@dataclass
class ReplayReport:
    """The replay of one node: its inputs, each output's comparison, the verdict."""

    bag: Path
    node: str
    context_source: str
    tolerance: float
    inputs: dict[str, int]
    outputs: dict[str, TopicComparison]
    dropped_by_node: dict[str, int]
    stalled: bool
    wall_s: float

    @property
    def identical(self) -> bool:
        """Every output topic identical within the tolerance."""
        return bool(self.outputs) and all(
            c.identical(self.tolerance) for c in self.outputs.values()
        )

    @property
    def max_abs_diff(self) -> float:
        """The largest difference over every output topic."""
        return max((c.max_abs_diff for c in self.outputs.values()), default=math.inf)

    def format(self) -> str:
        """Return the report as printed by the command line."""
        lines = [f'offline replay of {self.node} on {self.bag}',
                 f'  run context: {self.context_source}',
                 '  inputs published: ' + ', '.join(f'{t} {n}' for t, n in self.inputs.items())]
        if self.dropped_by_node:
            lines.append(
                '  dropped by the node: '
                + ', '.join(f'{t} {n}' for t, n in self.dropped_by_node.items())
            )
        if self.stalled:
            lines.append('  note: the node stopped answering for a while (bounded waits expired)')
        width = max(len(t) for t in self.outputs) if self.outputs else 0
        for c in self.outputs.values():
            line = (f'  {c.topic:<{width}}  compared {c.compared:5d}  missing {c.missing:4d}  '
                    f'extra {c.extra:4d}  max |diff| {c.max_abs_diff:.3g}')
            if c.max_abs_diff > 0 and c.worst_field is not None:
                line += f'  (worst: {c.worst_field} at t={c.worst_stamp_s:.2f} s)'
            if c.beyond_inputs:
                line += f'  [{c.beyond_inputs} recorded after the last input, ignored]'
            lines.append(line)
        verdict = 'IDENTICAL' if self.identical else 'DIFFERENT'
        lines.append(
            f'  result: {verdict} (tolerance {self.tolerance:g}; {self.wall_s:.1f} s wall)'
        )
        return '\n'.join(lines)


def _flatten(value: Any, prefix: str, out: dict[str, Any]) -> None:
    if hasattr(value, 'get_fields_and_field_types'):
        for name in value.get_fields_and_field_types():
            _flatten(getattr(value, name), f'{prefix}.{name}' if prefix else name, out)
    elif isinstance(value, (str, bytes, bool, int, float)):
        out[prefix] = value
    else:
        try:
            items = list(value)
        except TypeError:
            out[prefix] = value
            return
        out[f'{prefix}.len'] = len(items)
        for i, item in enumerate(items):
            _flatten(item, f'{prefix}[{i}]', out)


def _diff(a: Any, b: Any) -> float:
    if isinstance(a, (str, bytes)) or isinstance(b, (str, bytes)):
        return 0.0 if a == b else math.inf
    fa, fb = float(a), float(b)
    if math.isnan(fa) or math.isnan(fb):
        return 0.0 if math.isnan(fa) and math.isnan(fb) else math.inf
    if fa == fb:
        return 0.0
    return abs(fa - fb)


def _pattern(key: str) -> str:
    return re.sub(r'\[\d+\]', '[*]', key)


def compare_messages(recorded: Any, replayed: Any) -> dict[str, float]:
    """Per field (indices generalised to ``[*]``): max abs difference (inf = mismatch)."""
    fa: dict[str, Any] = {}
    fb: dict[str, Any] = {}
    _flatten(recorded, '', fa)
    _flatten(replayed, '', fb)
    out: dict[str, float] = {}
    for key in fa.keys() | fb.keys():
        d = _diff(fa[key], fb[key]) if key in fa and key in fb else math.inf
        pat = _pattern(key)
        out[pat] = max(out.get(pat, 0.0), d)
    return out


def _stamp_ns(msg: Any) -> int:
    return int(msg.header.stamp.sec) * 1_000_000_000 + int(msg.header.stamp.nanosec)


def compare_topic(topic: str, recorded: Mapping[int, list[tuple[bytes, Any]]],
                  replayed: Mapping[int, list[tuple[bytes, Any]]],
                  horizon: int) -> TopicComparison:
    """Compare one topic's (bytes, message) lists by stamp.

    Compare one topic's (bytes, message) lists by stamp; stamps after ``horizon`` (the
    last stamp of every input) are not expected.
    """
    c = TopicComparison(topic=topic)
    c.beyond_inputs = sum(len(v) for s, v in recorded.items() if s > horizon)
    c.replayed = sum(len(v) for v in replayed.values())
    for stamp in sorted(s for s in recorded if s <= horizon):
        rec = recorded[stamp]
        c.recorded += len(rec)
        rep = replayed.get(stamp, [])
        c.missing += max(0, len(rec) - len(rep))
        for (rb, rm), (pb, pm) in zip(rec, rep):
            c.compared += 1
            if rb == pb:
                continue
            for key, d in compare_messages(rm, pm).items():
                if d > 0:
                    c.field_max[key] = max(c.field_max.get(key, 0.0), d)
                if d > c.max_abs_diff:
                    c.max_abs_diff, c.worst_field, c.worst_stamp_s = d, key, stamp * 1e-9
    for stamp, rep in replayed.items():
        n_rec = len(recorded.get(stamp, [])) if stamp <= horizon else 0
        c.extra += max(0, len(rep) - n_rec)
    return c
