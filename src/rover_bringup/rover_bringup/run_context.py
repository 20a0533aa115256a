"""The context of a recorded run: its parameter, scenario and override text (pure: no rclpy).

The launcher's recorder stores the texts in the bag's ``rover_run`` metadata record
(:data:`RUN_METADATA`, keys :data:`PARAMS_KEY`, :data:`SCENARIO_KEY`, :data:`OVERRIDES_KEY`);
figures and offline replay read them back with :func:`load_run_context`. Explicit files
replace the recorded texts; what is neither recorded nor given comes from the package config.
"""
from __future__ import annotations

import tempfile
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping

from rover_bag import BagReader, strict_yaml

__all__ = ['OVERRIDES_KEY', 'PARAMS_KEY', 'RUN_METADATA', 'RunContext', 'RunContextError',
           'SCENARIO_KEY', 'load_run_context']

RUN_METADATA = 'rover_run'          # metadata record name written by the launcher
PARAMS_KEY = 'params_yaml'
SCENARIO_KEY = 'scenario_yaml'
OVERRIDES_KEY = 'overrides_yaml'    # optional: YAML {node: {param: value}} of --set values


class RunContextError(ValueError):
    """The run context cannot be read or resolved (one line, of bounded length)."""

    def __init__(self, message: object) -> None:
        super().__init__(strict_yaml.one_line(message))


@dataclass
class RunContext:
    """Parameter/scenario text of a run and where it came from."""

    params_text: str
    scenario_text: str | None                 # None: the run used the params' own values
    overrides: dict[str, dict[str, Any]] = field(default_factory=dict)
    source: str = ''
    params_label: str = 'params'            # how messages name the texts' origins
    scenario_label: str = 'scenario'

    def write(self, directory: str | Path) -> tuple[Path, Path | None]:
        """Write the texts into ``directory``; returns (params path, scenario path or None)."""
        d = Path(directory)
        params = d / 'run_params.yaml'
        params.write_text(self.params_text)
        scenario = None
        if self.scenario_text is not None:
            scenario = d / 'run_scenario.yaml'
            scenario.write_text(self.scenario_text)
        return params, scenario

    def relabel(self, text: str, directory: str | Path) -> str:
        """Name the texts' origins instead of the temporary files written by :meth:`write`."""
        d = Path(directory)
        return (text.replace(str(d / 'run_params.yaml'), self.params_label)
                .replace(str(d / 'run_scenario.yaml'), self.scenario_label))

    def values(self) -> dict[str, dict[str, Any]]:
        """Every node's resolved parameter values with the scenario applied per node."""
        from rover_bringup.config import resolve_all
        from rover_guidance.settings import apply_scenario as guidance_scenario
        from rover_sim.settings import apply_scenario as sim_scenario
        from rover_slam.settings import apply_scenario as slam_scenario

        with tempfile.TemporaryDirectory(prefix='rover_ctx_') as tmp:
            params, scenario = self.write(tmp)
            try:
                values = resolve_all(params, scenario, self.overrides)
                out = {
                    'simulator': sim_scenario(values['simulator'])[0],
                    'range_bearing_sensor': sim_scenario(values['range_bearing_sensor'])[0],
                    'ekf_slam': slam_scenario(values['ekf_slam']),
                    'potential_guidance': guidance_scenario(values['potential_guidance']),
                    'dac_observer': dict(values['dac_observer']),
                    'di_controller': dict(values['di_controller']),
                }
            except ValueError as exc:
                raise RunContextError(
                    f'invalid run context: {self.relabel(str(exc), tmp)}'
                ) from exc
        for v in out.values():
            v.pop('scenario_file', None)  # the temporary file is gone
        return out


def _default_path(name: str) -> Path:
    """Return a file of the package config."""
    from rover_bringup.config import default_config_path
    return default_config_path(name)


def _read_text(path: str | Path, what: str) -> str:
    """Return the text of ``path``; RunContextError names the file when it cannot be read."""
    try:
        return Path(path).read_text()
    except OSError as exc:
        raise RunContextError(f'cannot read {what} file {path}: {exc.strerror or exc}') from exc


def _pick_source(what: str, given: str | Path | None, meta: Mapping[str, str], key: str,
                 default_name: str, sources: list[str], *, optional: bool = False,
                 ) -> tuple[Any, str]:
    """Return (text, label) of the ``what`` file: given > the bag's record > the default.

    ``optional``: an empty name or recorded text means no file (text None). Appends the
    source's description to ``sources``.
    """
    recorded = f"the bag's {RUN_METADATA!r} record"
    if given is not None:
        if optional and not str(given):
            sources.append(f'no {what}')
            return None, ''
        sources.append(f'{what} {given}')
        return _read_text(given, what), str(given)
    if key in meta:
        sources.append(f'{what} from {recorded}')
        return (meta[key] or None) if optional else meta[key], f'{key} of {recorded}'
    path = _default_path(default_name)
    sources.append(f'{what} {path} (default)')
    return _read_text(path, what), str(path)


def load_run_context(reader: BagReader | None, *, params: str | Path | None = None,
                     scenario: str | Path | None = None,
                     overrides: Mapping[str, Mapping[str, Any]] | None = None) -> RunContext:
    """Run context: explicit files > the bag's ``rover_run`` record > package defaults.

    ``scenario=''`` means "no scenario file" (the params' own start/regions/landmarks).
    ``overrides`` are applied on top of any recorded ``overrides_yaml``.
    """
    meta = reader.metadata(RUN_METADATA) if reader is not None else None
    meta = meta or {}
    sources: list[str] = []
    params_text, params_label = _pick_source('params', params, meta, PARAMS_KEY, 'params.yaml',
                                             sources)
    scenario_text, scenario_label = _pick_source('scenario', scenario, meta, SCENARIO_KEY,
                                                 'scenario_paper.yaml', sources, optional=True)
    merged: dict[str, dict[str, Any]] = {}
    if meta.get(OVERRIDES_KEY):
        try:
            recorded = strict_yaml.load(meta[OVERRIDES_KEY], source=f"the bag's {OVERRIDES_KEY}"
                                        ) or {}
        except strict_yaml.StrictYamlError as exc:
            raise RunContextError(f'{exc} (not valid YAML)') from exc
        if not isinstance(recorded, Mapping):
            raise RunContextError(f"the bag's {OVERRIDES_KEY} must map node -> {{param: value}}")
        for node, vals in recorded.items():
            merged.setdefault(str(node), {}).update(dict(vals or {}))
        sources.append('recorded overrides')
    for node, vals in (overrides or {}).items():
        merged.setdefault(node, {}).update(vals)
    if overrides:
        sources.append('--set overrides')
    return RunContext(params_text=params_text, scenario_text=scenario_text, overrides=merged,
                      source=', '.join(sources), params_label=params_label,
                      scenario_label=scenario_label)
