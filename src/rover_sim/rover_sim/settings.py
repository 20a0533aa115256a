"""Parameters of the simulator and sensor nodes, and the cores they build (no rclpy).

Every default is defined once, in the ParamSpecs below: the core dataclasses have required
fields and are built from resolved values. :func:`default_values` and
:func:`default_rover_parameters` give tests the defaults. The steppers are built in
``rover_sim.stepper`` (``build_sim_stepper``, ``build_sensor_stepper``).
"""
from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass
from typing import Any, Mapping, Sequence

import numpy as np

from rover_common import graph, limits, paper
from rover_common.params import ParamSpec, resolve
from rover_common.run_end import PROGRESS_CELL_M, PROGRESS_FRESH_S, PROGRESS_M
from rover_common.scenario import Scenario, load_scenario
from rover_sim.dynamics import CrawlerDynamics, OdometryNoise, RoverParameters, RoverState
from rover_sim.sensor import RangeBearingSensor, SensorConfig
from rover_sim.terrain import ResistanceField, RoughRegion, SoilParameters, nominal_resistance

# Independent random streams spawned from the scenario seed (fixed index per consumer).
ODOMETRY_STREAM = 0
SENSOR_STREAM = 1


def rng_stream(seed: int, index: int) -> np.random.Generator:
    """Deterministic generator ``index`` of ``SeedSequence(seed).spawn``."""
    return np.random.default_rng(np.random.SeedSequence(seed).spawn(index + 1)[index])


def P(name: str, default: Any, description: str, source: str = 'ours') -> ParamSpec:
    """One ParamSpec (positional shorthand for the tables below)."""
    return ParamSpec(name=name, default=default, description=description, source=source)


COMMON_SPECS = (
    P('dt_s', paper.DT_S, 'control/sampling period [s] (Table II)', 'paper'),
    P('scenario_file', '',
      'scenario YAML; its start/goal/regions/landmarks/seed override the parameters'),
    P('seed', 1, 'random seed of the run'),
)

SIM_SPECS = COMMON_SPECS + (
    P('clock_mode', 'lockstep', "'lockstep' (step when the command for the current step "
      "arrives) or 'realtime' (step on the wall clock)"),
    P('command_timeout_s', 2.0, 'lockstep: wall time to wait for a command before holding '
      'the last one and warning [s]'),
    P('startup_timeout_s', 30.0, 'wall time to wait for the start barrier before step 0, '
      'and for the command of step 0 [s]'),
    P('start_barrier_nodes', ','.join(n for n in graph.NODES if n != 'simulator'),
      'comma-separated node names that must announce ready (inputs matched) before step 0 '
      '(default: the graph table\'s other nodes, so six `ros2 run`s start together); empty: '
      'wait only for a command publisher'),
    P('end_run', True, 'end the run here: at the goal plus the settle time (the guidance\'s '
      'hold flag, rover_common.run_end) or at the duration, log the reason and exit 0; the '
      'launcher sets it false (its monitor ends the run)'),
    P('stats_file', '', 'JSON file the step/latency statistics are written to on shutdown '
      '(empty: none)'),
    P('duration_s', 400.0, 'simulated time after which the simulator stops stepping [s]'),
    P('no_progress_s', 120.0, "the run ends as 'no progress for N s' when for this long the "
      f"SLAM estimate has neither come {PROGRESS_M:g} m closer to the goal than ever before "
      f'nor entered a {PROGRESS_CELL_M:g} m square it had not visited, or when it has spent '
      'this long since its last new best distance on ground it had been on (a square first '
      f'entered more than {PROGRESS_FRESH_S:g} s before) [s] (rover_common.run_end; the '
      'headless runner and the launcher; 0 = never)'),
    P('substeps', 9, 'internal integration steps per control period'),
    P('start_pose', [1.0, 3.0, 0.0], 'start x [m], y [m] (Table II), psi [rad] (ours)'),
    P('rough_regions', [2.15, 3.1917, 0.5, 1.5, 40.0],
      'rough discs, flat [x, y, radius, C_c, L_c] per region (eq. 44)'),
    P('mass_kg', paper.MASS_KG, 'rover mass m [kg] (Table I)', 'paper'),
    P('inertia_kgm2', paper.INERTIA_KGM2, 'yaw inertia J [kg m^2] (Table I)', 'paper'),
    P('half_length_l_m', 0.075, 'half track length l [m] (Table I: 2l = 0.150)', 'paper'),
    P('half_gauge_b_m', paper.HALF_GAUGE_B_M, 'half track gauge b [m] (Table I: 2b = 0.110)',
      'paper'),
    P('slip_nominal', 0.05, 'track slip ratio a on normal ground'),
    P('slip_rough', 0.25, 'track slip ratio a inside a rough region'),
    P('gravity_mps2', 1.62, 'planet gravity g [m/s^2] (Moon)'),
    P('friction_coeff_mu_x', 0.2, 'mu_x of eq. (4)'),
    P('soil_exponent_n', 1.0, 'soil exponent n of eq. (5)'),
    P('soil_k_c', 1400.0, 'k_c of eq. (5) [N/m^(n+1)]'),
    P('soil_k_phi', 820000.0, 'k_phi of eq. (5) [N/m^(n+2)]'),
    P('track_width_b_w_m', 0.03, 'track width b_w of eq. (5) [m]'),
    P('bulldozing_u', 1.0, 'u of eq. (6) [-]'),
    P('bulldozing_q_a_n', 0.005, 'Q_a of eq. (6) [N]'),
    P('odom_speed_std_mps', 0.002, 'odometry speed noise std [m/s]'),
    P('odom_yaw_rate_std_radps', 0.005, 'odometry yaw-rate noise std [rad/s]'),
)

SENSOR_SPECS = COMMON_SPECS + (
    P('landmarks', [2.0, 2.2, 3.0, 4.4], 'landmark map, flat [x, y] pairs [m]'),
    P('max_range_m', 3.0, 'sensor range limit [m]'),
    P('min_range_m', 0.05, 'sensor blind zone: nothing is reported closer than this [m]'),
    P('field_of_view_rad', math.pi, 'sensor field of view, full angle [rad]'),
    P('range_noise_std_m', 0.01, 'range noise std [m] (Table III)', 'paper'),
    P('bearing_noise_std_rad', math.pi / 180.0, 'bearing noise std [rad] (Table III)',
      'paper'),
)
del P


def default_values(specs: Sequence[ParamSpec] = SIM_SPECS) -> dict[str, Any]:
    """Return the resolved defaults of ``specs`` (``SIM_SPECS`` or ``SENSOR_SPECS``)."""
    return resolve(specs, {})


def apply_scenario(values: Mapping[str, Any]) -> tuple[dict[str, Any], Scenario | None]:
    """Overlay the scenario file (if any) on resolved values.

    Sensor values (those with ``landmarks``) also get the scenario's ``landmark_dropouts``
    windows (not a parameter: only a scenario file sets them).
    """
    out = dict(values)
    path = out.get('scenario_file', '')
    if not path:
        return out, None
    sc = load_scenario(path)
    out['seed'] = sc.seed
    if 'start_pose' in out:
        out['start_pose'] = list(sc.start)
    if 'rough_regions' in out:
        out['rough_regions'] = sc.regions_flat
    if 'landmarks' in out:
        out['landmarks'] = sc.landmarks_flat
        out['landmark_dropouts'] = tuple(tuple(w) for w in sc.landmark_dropouts)
    if 'duration_s' in out:
        out['duration_s'] = sc.duration_s
    return out, sc


class SettingsError(ValueError):
    """Parameters that do not form a valid simulator/sensor."""


@dataclass(frozen=True)
class SimCore:
    """The simulator's cores: dynamics (eqs. 1-6, 44), odometry noise, start state, dT."""

    dynamics: CrawlerDynamics
    odometry_noise: OdometryNoise
    start: RoverState
    dt_s: float


def regions_from_flat(flat: Sequence[float]) -> list[RoughRegion]:
    """``[x, y, radius, C_c, L_c, ...]`` -> rough regions of eq. (44)."""
    if len(flat) % 5:
        raise SettingsError(f'rough_regions needs 5 numbers per region, got {len(flat)}')
    return [RoughRegion(x_m=flat[i], y_m=flat[i + 1], radius_m=flat[i + 2],
                        strength_c_c=flat[i + 3], sharpness_l_c=flat[i + 4])
            for i in range(0, len(flat), 5)]


def rover_parameters(v: Mapping[str, Any]) -> RoverParameters:
    """Table I rover and our slip model from resolved simulator values."""
    return RoverParameters(mass_kg=v['mass_kg'], inertia_kgm2=v['inertia_kgm2'],
                           half_length_l_m=v['half_length_l_m'],
                           half_gauge_b_m=v['half_gauge_b_m'],
                           slip_nominal=v['slip_nominal'], slip_rough=v['slip_rough'])


def default_rover_parameters(**changes: Any) -> RoverParameters:
    """Return the rover of the default simulator values (``SIM_SPECS``) with ``changes``."""
    return dataclasses.replace(rover_parameters(default_values(SIM_SPECS)), **changes)


def soil_parameters(v: Mapping[str, Any]) -> SoilParameters:
    """Soil constants of eqs. (4)-(6) from resolved simulator values."""
    return SoilParameters(gravity_mps2=v['gravity_mps2'],
                          friction_coeff_mu_x=v['friction_coeff_mu_x'],
                          exponent_n=v['soil_exponent_n'], cohesion_k_c=v['soil_k_c'],
                          friction_k_phi=v['soil_k_phi'],
                          track_width_b_w_m=v['track_width_b_w_m'],
                          bulldozing_u=v['bulldozing_u'], bulldozing_q_a_n=v['bulldozing_q_a_n'])


def odometry_noise(v: Mapping[str, Any]) -> OdometryNoise:
    """Track odometry noise from resolved simulator values."""
    return OdometryNoise(speed_std_mps=v['odom_speed_std_mps'],
                         yaw_rate_std_radps=v['odom_yaw_rate_std_radps'])


def sensor_config(v: Mapping[str, Any]) -> SensorConfig:
    """Range/bearing sensor configuration from resolved sensor values."""
    return SensorConfig(max_range_m=v['max_range_m'], min_range_m=v['min_range_m'],
                        field_of_view_rad=v['field_of_view_rad'],
                        range_noise_std_m=v['range_noise_std_m'],
                        bearing_noise_std_rad=v['bearing_noise_std_rad'])


def _check_node_values(v: Mapping[str, Any]) -> None:
    if v['clock_mode'] not in ('lockstep', 'realtime'):
        raise SettingsError("clock_mode must be 'lockstep' or 'realtime', "
                            f"got {v['clock_mode']!r}")
    if v['command_timeout_s'] <= 0.0 or v['duration_s'] <= 0.0:
        raise SettingsError('command_timeout_s and duration_s must be > 0')
    if v['startup_timeout_s'] <= 0.0:
        raise SettingsError('startup_timeout_s must be > 0')
    if not v['no_progress_s'] >= 0.0:
        raise SettingsError('no_progress_s must be >= 0 (0 = never)')


def build_sim(v: Mapping[str, Any]) -> SimCore:
    """Build the simulator cores from resolved values (raises ValueError subclasses)."""
    if v['dt_s'] <= 0.0:
        raise SettingsError('dt_s must be > 0')
    _check_node_values(v)
    try:  # the run's bounds (rover_common.limits): a finite run in time and memory
        limits.check_run_length(v['dt_s'], v['duration_s'])
        regions = regions_from_flat(v['rough_regions'])
        limits.check_world(v['start_pose'], v['start_pose'], [],
                           [(r.x_m, r.y_m, r.radius_m) for r in regions])
    except limits.LimitError as exc:
        raise SettingsError(str(exc)) from None
    if len(v['start_pose']) != 3:
        raise SettingsError('start_pose needs [x, y, psi]')
    rover = rover_parameters(v)
    soil = soil_parameters(v)
    r0 = nominal_resistance(mass_kg=rover.mass_kg, half_length_l_m=rover.half_length_l_m,
                            soil=soil)
    field = ResistanceField(nominal_resistance_n=r0,
                            regions=regions_from_flat(v['rough_regions']))
    x, y, psi = v['start_pose']
    return SimCore(CrawlerDynamics(rover=rover, field=field, substeps=v['substeps']),
                   odometry_noise(v), RoverState(x, y, psi, 0.0, 0.0), v['dt_s'])


def build_sensor(v: Mapping[str, Any]) -> RangeBearingSensor:
    """Build the range/bearing sensor (eqs. 39-40) from resolved values (raises ValueError)."""
    flat = v['landmarks']
    if len(flat) % 2:
        raise SettingsError(f'landmarks needs [x, y] pairs, got {len(flat)} numbers')
    if len(flat) // 2 > limits.MAX_LANDMARKS:
        raise SettingsError(f'{len(flat) // 2} landmarks, more than {limits.MAX_LANDMARKS}')
    return RangeBearingSensor(config=sensor_config(v),
                              landmarks_xy=[flat[i:i + 2] for i in range(0, len(flat), 2)])

