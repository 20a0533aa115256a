"""Parameters of the simulator and sensor nodes, and the cores they build (no rclpy)."""
from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any, Mapping

import numpy as np

from rover_common.params import ParamSpec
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


COMMON_SPECS = (
    ParamSpec(name='dt_s', default=0.09, source='paper', description='control/sampling period [s] (Table II)'),
    ParamSpec(name='scenario_file', default='', description='scenario YAML; its start/goal/regions/landmarks/seed override the parameters'),
    ParamSpec(name='seed', default=1, description='random seed of the run'),
)

SIM_SPECS = COMMON_SPECS + (
    ParamSpec(name='clock_mode', default='lockstep', description="'lockstep' (step when the command for the current step arrives) or 'realtime' (step on the wall clock)"),
    ParamSpec(name='command_timeout_s', default=2.0, description='lockstep: wall time to wait for a command before holding the last one and warning [s]'),
    ParamSpec(name='duration_s', default=400.0, description='simulated time after which the simulator stops stepping [s]'),
    ParamSpec(name='substeps', default=9, description='internal integration steps per control period'),
    ParamSpec(name='start_pose', default=[1.0, 3.0, 0.0], description='start x [m], y [m] (Table II), psi [rad] (ours)'),
    ParamSpec(name='rough_regions', default=[2.15, 3.1917, 0.5, 1.5, 40.0], description='rough discs, flat [x, y, radius, C_c, L_c] per region (eq. 44)'),
    ParamSpec(name='mass_kg', default=0.480, source='paper', description='rover mass m [kg] (Table I)'),
    ParamSpec(name='inertia_kgm2', default=0.00594, source='paper', description='yaw inertia J [kg m^2] (Table I)'),
    ParamSpec(name='half_length_l_m', default=0.075, source='paper', description='half track length l [m] (Table I: 2l = 0.150)'),
    ParamSpec(name='half_gauge_b_m', default=0.055, source='paper', description='half track gauge b [m] (Table I: 2b = 0.110)'),
    ParamSpec(name='slip_nominal', default=0.05, description='track slip ratio a on normal ground'),
    ParamSpec(name='slip_rough', default=0.25, description='track slip ratio a inside a rough region'),
    ParamSpec(name='gravity_mps2', default=1.62, description='planet gravity g [m/s^2] (Moon)'),
    ParamSpec(name='friction_coeff_mu_x', default=0.2, description='mu_x of eq. (4)'),
    ParamSpec(name='soil_exponent_n', default=1.0, description='soil exponent n of eq. (5)'),
    ParamSpec(name='soil_k_c', default=1400.0, description='k_c of eq. (5) [N/m^(n+1)]'),
    ParamSpec(name='soil_k_phi', default=820000.0, description='k_phi of eq. (5) [N/m^(n+2)]'),
    ParamSpec(name='track_width_b_w_m', default=0.03, description='track width b_w of eq. (5) [m]'),
    ParamSpec(name='bulldozing_u', default=1.0, description='u of eq. (6) [-]'),
    ParamSpec(name='bulldozing_q_a_n', default=0.005, description='Q_a of eq. (6) [N]'),
    ParamSpec(name='odom_speed_std_mps', default=0.002, description='odometry speed noise std [m/s]'),
    ParamSpec(name='odom_yaw_rate_std_radps', default=0.005, description='odometry yaw-rate noise std [rad/s]'),
)

SENSOR_SPECS = COMMON_SPECS + (
    ParamSpec(name='landmarks', default=[2.0, 2.2, 3.0, 4.4], description='landmark map, flat [x, y] pairs [m]'),
    ParamSpec(name='max_range_m', default=3.0, description='sensor range limit [m]'),
    ParamSpec(name='min_range_m', default=0.05, description='sensor blind zone: nothing is reported closer than this [m]'),
    ParamSpec(name='field_of_view_rad', default=math.pi, description='sensor field of view, full angle [rad]'),
    ParamSpec(name='range_noise_std_m', default=0.01, source='paper', description='range noise std [m] (Table III)'),
    ParamSpec(name='bearing_noise_std_rad', default=math.pi / 180.0, source='paper', description='bearing noise std [rad] (Table III)'),
)


def apply_scenario(values: Mapping[str, Any]) -> tuple[dict[str, Any], Scenario | None]:
    """Overlay the scenario file (if any) on resolved values."""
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
    if 'duration_s' in out:
        out['duration_s'] = sc.duration_s
    return out, sc


class SettingsError(ValueError):
    """Parameters that do not form a valid simulator/sensor."""


@dataclass(frozen=True)
class SimCore:
    dynamics: CrawlerDynamics
    odometry_noise: OdometryNoise
    start: RoverState
    dt_s: float


def regions_from_flat(flat: list[float]) -> list[RoughRegion]:
    if len(flat) % 5:
        raise SettingsError(f'rough_regions needs 5 numbers per region, got {len(flat)}')
    return [RoughRegion(x_m=flat[i], y_m=flat[i + 1], radius_m=flat[i + 2],
                        strength_c_c=flat[i + 3], sharpness_l_c=flat[i + 4])
            for i in range(0, len(flat), 5)]


def build_sim(v: Mapping[str, Any]) -> SimCore:
    """Simulator cores from resolved parameter values (raises ValueError subclasses)."""
    if v['dt_s'] <= 0.0:
        raise SettingsError('dt_s must be > 0')
    if v['clock_mode'] not in ('lockstep', 'realtime'):
        raise SettingsError(f"clock_mode must be 'lockstep' or 'realtime', got {v['clock_mode']!r}")
    if v['command_timeout_s'] <= 0.0 or v['duration_s'] <= 0.0:
        raise SettingsError('command_timeout_s and duration_s must be > 0')
    if len(v['start_pose']) != 3:
        raise SettingsError('start_pose needs [x, y, psi]')
    rover = RoverParameters(mass_kg=v['mass_kg'], inertia_kgm2=v['inertia_kgm2'],
                            half_length_l_m=v['half_length_l_m'], half_gauge_b_m=v['half_gauge_b_m'],
                            slip_nominal=v['slip_nominal'], slip_rough=v['slip_rough'])
    soil = SoilParameters(gravity_mps2=v['gravity_mps2'], friction_coeff_mu_x=v['friction_coeff_mu_x'],
                          exponent_n=v['soil_exponent_n'], cohesion_k_c=v['soil_k_c'],
                          friction_k_phi=v['soil_k_phi'], track_width_b_w_m=v['track_width_b_w_m'],
                          bulldozing_u=v['bulldozing_u'], bulldozing_q_a_n=v['bulldozing_q_a_n'])
    r0 = nominal_resistance(mass_kg=rover.mass_kg, half_length_l_m=rover.half_length_l_m, soil=soil)
    field = ResistanceField(nominal_resistance_n=r0, regions=regions_from_flat(v['rough_regions']))
    x, y, psi = v['start_pose']
    return SimCore(CrawlerDynamics(rover=rover, field=field, substeps=v['substeps']),
                   OdometryNoise(speed_std_mps=v['odom_speed_std_mps'],
                                 yaw_rate_std_radps=v['odom_yaw_rate_std_radps']),
                   RoverState(x, y, psi, 0.0, 0.0), v['dt_s'])


def build_sensor(v: Mapping[str, Any]) -> RangeBearingSensor:
    flat = v['landmarks']
    if len(flat) % 2:
        raise SettingsError(f'landmarks needs [x, y] pairs, got {len(flat)} numbers')
    cfg = SensorConfig(max_range_m=v['max_range_m'], min_range_m=v['min_range_m'], field_of_view_rad=v['field_of_view_rad'],
                       range_noise_std_m=v['range_noise_std_m'],
                       bearing_noise_std_rad=v['bearing_noise_std_rad'])
    return RangeBearingSensor(config=cfg, landmarks_xy=[flat[i:i + 2] for i in range(0, len(flat), 2)])
