"""Run configuration: params file, scenario file and ``--set`` overrides -> every node's values.

Pure (no rclpy). The node names, their ParamSpecs and the keys a scenario file sets all come
from the graph table (``rover_common.graph``); the headless runner, the launcher, the
campaign and offline replay resolve a configuration here, as the graph's nodes would.
"""
from __future__ import annotations

from pathlib import Path
from typing import Any, Mapping, Sequence

from rover_bag import strict_yaml
from rover_common import graph
from rover_common.intruders import GUARD_SPECS
from rover_common.params import ParamSpec, load_params_file, node_params, resolve

NODE_SPECS: dict[str, Sequence[ParamSpec]] = {
    name: entry.param_specs() for name, entry in graph.NODES.items()}
# parameters every node declares beside its specs: rclpy's clock, and the foreign-publisher
# guard of rover_common.ros.RoverNode (rover_common.intruders)
ROS_BUILTINS = {'use_sim_time'} | {s.name for s in GUARD_SPECS}
CONFIG_DIR = Path(__file__).resolve().parent.parent / 'config'
# Parameters that a scenario file sets; overriding them with --set while a scenario is in use
# would be silently undone by the scenario, so it is refused with a clear message instead.
SCENARIO_KEYS: dict[str, frozenset[str]] = {
    name: entry.scenario_keys for name, entry in graph.NODES.items() if entry.scenario_keys}


def default_config_path(name: str) -> Path:
    """Return a config file from the source tree, or from the installed share directory."""
    local = CONFIG_DIR / name
    if local.exists():
        return local
    try:
        from ament_index_python.packages import get_package_share_directory
        return Path(get_package_share_directory('rover_bringup')) / 'config' / name
    except Exception:  # noqa: BLE001 - fall back to the source path for the error message
        return local


class RunError(ValueError):
    """The run could not be configured (one line, of bounded length)."""

    def __init__(self, message: object) -> None:
        super().__init__(strict_yaml.one_line(message))


def parse_overrides(items: Sequence[str]) -> dict[str, dict[str, Any]]:
    """``node.param=value`` (value parsed as YAML) -> {node: {param: value}}."""
    out: dict[str, dict[str, Any]] = {}
    for item in items:
        key, sep, raw = item.partition('=')
        node, dot, param = key.partition('.')
        if not sep or not dot or not node or not param:
            raise RunError(f'override {strict_yaml.brief(item)} must look like node.param=value')
        try:
            value = strict_yaml.load(raw, source=f'override {key}')
        except strict_yaml.StrictYamlError as exc:
            raise RunError(f'override {strict_yaml.brief(item)}: value is not valid YAML '
                           f'({exc.problem})') from exc
        if isinstance(value, str):
            try:
                value = float(value)  # YAML 1.1 reads 1e3 as a string
            except ValueError:
                pass
        out.setdefault(node, {})[param] = value
    return out


def resolve_all(params_path: str | Path, scenario_path: str | Path | None,
                overrides: Mapping[str, Mapping[str, Any]] | None = None,
                ) -> dict[str, dict[str, Any]]:
    """Every node's parameter values as the graph's nodes would resolve them."""
    params = load_params_file(params_path)
    overrides = overrides or {}
    unknown = set(overrides) - set(NODE_SPECS)
    if unknown:
        raise RunError(f'unknown node(s) in overrides: {sorted(unknown)}')
    if scenario_path:
        for node, over in overrides.items():
            clash = sorted(set(over) & SCENARIO_KEYS.get(node, set()))
            if clash:
                raise RunError(f'{node}.{clash[0]} is set by the scenario file {scenario_path}; '
                               "edit the scenario (or pass --scenario '' to use the params file)")
    out = {}
    for node, specs in NODE_SPECS.items():
        values = {k: v for k, v in node_params(params, node).items() if k not in ROS_BUILTINS}
        values.update(overrides.get(node, {}))
        if scenario_path:
            values['scenario_file'] = str(scenario_path)
        out[node] = resolve(specs, values)
    return out


def validate_all(values: Mapping[str, Mapping[str, Any]]) -> None:
    """Build every node's core once from resolved values: raises the core's error."""
    for name, entry in graph.NODES.items():
        entry.build_stepper(values[name])
