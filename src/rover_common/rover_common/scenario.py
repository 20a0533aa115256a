"""Scenario description (start, goal, rough regions, landmarks, seed), swappable as a YAML file.

Pure core: no rclpy. File format::

    scenario:
      name: paper
      seed: 1
      start: [1.0, 3.0, 0.0]      # x [m], y [m], psi [rad]
      goal: [7.0, 4.0]            # x [m], y [m]
      duration_s: 400.0           # run time limit
      rough_regions:
        - {x_m: 2.4, y_m: 3.23, radius_m: 0.5, strength_c_c: 1.5, sharpness_l_c: 40.0}
      landmarks: [[2.0, 2.0], [3.0, 4.5]]
      landmark_dropouts: [[30.0, 45.0]]   # optional: the sensor sees nothing in [30, 45) s

start, goal, rough_regions (may be []) and landmarks are required; name, seed (0),
duration_s (400 s) have defaults, listed in ``defaults_used``; landmark_dropouts is optional.
"""
from __future__ import annotations

import hashlib
import math
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Mapping

from rover_bag.strict_yaml import brief, one_line
from rover_common import limits
from rover_common.params import parse_yaml, read_yaml_bytes


# start, goal, rough_regions and landmarks must be given; these have defaults (README), and a
# run prints the ones it used (Scenario.defaults_used).
REQUIRED = ('start', 'goal', 'rough_regions', 'landmarks')
DEFAULTS: dict[str, Any] = {'name': 'unnamed', 'seed': 0, 'duration_s': 400.0}
OPTIONAL = ('landmark_dropouts',)  # absent = none


class ScenarioError(ValueError):
    """A scenario file or value is invalid (one line, of bounded length)."""

    def __init__(self, message: object) -> None:
        super().__init__(one_line(message))


@dataclass(frozen=True, kw_only=True)
class RegionSpec:
    """One rough region of a scenario: centre, radius and the roughness field's C_c, L_c."""

    x_m: float
    y_m: float
    radius_m: float = 0.5
    strength_c_c: float = 1.5
    sharpness_l_c: float = 40.0


@dataclass(frozen=True, kw_only=True)
class Scenario:
    """A validated scenario: start, goal, duration, rough regions and landmarks."""

    name: str
    seed: int
    start: tuple[float, float, float]
    goal: tuple[float, float]
    duration_s: float
    rough_regions: tuple[RegionSpec, ...]
    landmarks: tuple[tuple[float, float], ...]
    landmark_dropouts: tuple[tuple[float, float], ...] = ()
    defaults_used: tuple[str, ...] = ()  # optional keys the file left out (DEFAULTS)

    def __post_init__(self) -> None:
        if not isinstance(self.seed, int) or isinstance(self.seed, bool) or self.seed < 0:
            raise ScenarioError(f'seed must be an integer >= 0, got {brief(self.seed)}')
        for label, values in (('start', self.start), ('goal', self.goal)):
            if not all(math.isfinite(v) for v in values):
                raise ScenarioError(f'{label} must be finite, got {brief(values)}')
        if not math.isfinite(self.duration_s) or self.duration_s <= 0.0:
            raise ScenarioError(f'duration_s must be > 0, got {brief(self.duration_s)}')
        if not self.landmarks:
            raise ScenarioError('scenario needs at least one landmark '
                                '(the SLAM has nothing to map)')
        for lm in self.landmarks:
            if len(lm) != 2 or not all(math.isfinite(v) for v in lm):
                raise ScenarioError(f'landmark must be a finite [x, y] pair, got {brief(lm)}')
        for w in self.landmark_dropouts:
            if len(w) != 2 or not all(math.isfinite(v) for v in w) or not 0.0 <= w[0] < w[1]:
                raise ScenarioError(f'landmark_dropouts entries must be [t_start_s, t_end_s] with '
                                    f'0 <= t_start_s < t_end_s, got {brief(w)}')
        for r in self.rough_regions:
            vals = (r.x_m, r.y_m, r.radius_m, r.strength_c_c, r.sharpness_l_c)
            if not all(math.isfinite(v) for v in vals):
                raise ScenarioError(f'rough region values must be finite, got {brief(r, 200)}')
            if r.radius_m <= 0.0 or r.sharpness_l_c <= 0.0 or r.strength_c_c < 0.0:
                raise ScenarioError(f'rough region needs radius > 0, L_c > 0, C_c >= 0: '
                                    f'{brief(r, 200)}')
        try:  # the run's bounds (rover_common.limits)
            if self.duration_s > limits.MAX_DURATION_S:
                raise limits.LimitError(f'duration_s must be in (0, {limits.MAX_DURATION_S:g}] '
                                        f's, got {self.duration_s:.6g}')
            limits.check_world(self.start, self.goal, self.landmarks,
                               [(r.x_m, r.y_m, r.radius_m) for r in self.rough_regions])
        except limits.LimitError as exc:
            raise ScenarioError(str(exc)) from None

    # Flattened forms for ROS parameters (double arrays).
    @property
    def landmarks_flat(self) -> list[float]:
        """Return the landmarks as a flat [x0, y0, x1, y1, ...] list."""
        return [float(v) for lm in self.landmarks for v in lm]

    @property
    def regions_flat(self) -> list[float]:
        """Return the regions as a flat list of (x, y, radius, C_c, L_c) quintuples."""
        return [float(v) for r in self.rough_regions
                for v in (r.x_m, r.y_m, r.radius_m, r.strength_c_c, r.sharpness_l_c)]


def _floats(value: Any, n: int, label: str) -> tuple[float, ...]:
    try:
        out = tuple(float(v) for v in value)
    except (TypeError, ValueError) as exc:
        raise ScenarioError(
            f'{label} must be a list of {n} numbers, got {brief(value)}') from exc
    if len(out) != n:
        raise ScenarioError(f'{label} must have {n} numbers, got {len(out)}')
    return out


def scenario_from_mapping(data: Mapping[str, Any]) -> Scenario:
    """Build a Scenario from the ``scenario:`` mapping of a file."""
    try:
        return _scenario_from_mapping(data)
    except ScenarioError:
        raise
    except (TypeError, ValueError, AttributeError) as exc:
        raise ScenarioError(f'invalid scenario value: {exc}') from exc


def _number(data: Mapping[str, Any], key: str, default: float) -> float:
    value = data.get(key, default)
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise ScenarioError(f'{key} must be a number, got {brief(value)}')
    return float(value)


def _list(data: Mapping[str, Any], key: str, default: Any) -> Any:
    value = data.get(key, default)
    if value is None:
        return []
    if not isinstance(value, (list, tuple)):
        raise ScenarioError(f'{key} must be a list, got {brief(value)}')
    return value


def _scenario_from_mapping(data: Mapping[str, Any]) -> Scenario:
    if not isinstance(data, Mapping):
        raise ScenarioError('scenario must be a mapping')
    known = set(REQUIRED) | set(DEFAULTS) | set(OPTIONAL)
    unknown = set(data) - known
    if unknown:
        raise ScenarioError(f'unknown scenario keys: {brief(sorted(map(str, unknown)))}')
    missing = [k for k in REQUIRED if k not in data]
    if missing:
        raise ScenarioError(f'scenario needs {", ".join(missing)} '
                            f'(required: {", ".join(REQUIRED)}; rough_regions may be [])')
    try:
        regions = tuple(RegionSpec(**{k: float(v) for k, v in r.items()})
                        for r in _list(data, 'rough_regions', []))
    except (TypeError, AttributeError, ValueError) as exc:
        raise ScenarioError(f'bad rough_regions entry: {exc}') from exc
    landmarks = tuple(_floats(lm, 2, 'landmark') for lm in _list(data, 'landmarks', []))
    start = list(_list(data, 'start', None))
    if len(start) == 2:
        start = [*start, 0.0]
    seed = data.get('seed', DEFAULTS['seed'])
    if isinstance(seed, bool) or not isinstance(seed, int):
        raise ScenarioError(f'seed must be an integer, got {brief(seed)}')
    dropouts = tuple(_floats(w, 2, 'landmark_dropouts entry')
                     for w in _list(data, 'landmark_dropouts', []))
    return Scenario(name=str(data.get('name', DEFAULTS['name'])), seed=seed,
                    start=_floats(start, 3, 'start'),  # type: ignore[arg-type]
                    goal=_floats(_list(data, 'goal', None), 2, 'goal'),  # type: ignore[arg-type]
                    duration_s=_number(data, 'duration_s', DEFAULTS['duration_s']),
                    rough_regions=regions, landmarks=landmarks,  # type: ignore[arg-type]
                    landmark_dropouts=dropouts,  # type: ignore[arg-type]
                    defaults_used=tuple(f'{k}={DEFAULTS[k]!r}' for k in DEFAULTS if k not in data))


def load_scenario(path: str | Path) -> Scenario:
    """Read a scenario YAML file; raises ScenarioError with the file name on any problem.

    The file is read each time but parsed once per content: every stepper of a headless
    run (and its scoring) reads the same file, so the last Scenario is kept under the
    SHA-256 of the bytes it came from (a Scenario is immutable and holds no path).
    """
    p = Path(path)
    content = read_yaml_bytes(p, ScenarioError, 'scenario file')
    digest = hashlib.sha256(content).digest()
    parsed = _PARSED.get(digest)
    if parsed is not None:
        return parsed
    doc = parse_yaml(content, p, ScenarioError, 'scenario file')
    if not isinstance(doc, Mapping) or 'scenario' not in doc:
        raise ScenarioError(f'scenario file {p} must have a top-level "scenario:" mapping')
    try:
        scenario = scenario_from_mapping(doc['scenario'])
    except ScenarioError as exc:
        raise ScenarioError(f'{p}: {exc}') from exc
    _PARSED.clear()  # one entry: a run reads one scenario
    _PARSED[digest] = scenario
    return scenario


# SHA-256 of a scenario file's bytes -> its Scenario: the last one load_scenario parsed.
_PARSED: dict[bytes, Scenario] = {}
