"""Parameters of the DI controller node and the core they build (no rclpy)."""
from __future__ import annotations

from typing import Any, Mapping

from rover_common.params import ParamSpec
from rover_control.di import ControlError, ControllerConfig, DiController

CONTROLLER_SPECS = (
    ParamSpec(name='dt_s', default=0.09, source='paper', description='control period [s] (Table II)'),
    ParamSpec(name='scenario_file', default='', description='scenario YAML (unused by this node; accepted for a uniform launch)'),
    ParamSpec(name='mass_kg', default=0.480, source='paper', description='rover mass m [kg] (Table I)'),
    ParamSpec(name='inertia_kgm2', default=0.00594, source='paper', description='yaw inertia J [kg m^2] (Table I)'),
    ParamSpec(name='half_gauge_b_m', default=0.055, source='paper', description='half track gauge b [m] (Table I)'),
    ParamSpec(name='lqr_q', default=[100.0, 100.0], source='paper', description='LQR state weights Q (Table II), discrete LQR'),
    ParamSpec(name='lqr_r', default=1.0, source='paper', description='LQR input weight R (Table II)'),
    ParamSpec(name='max_track_thrust_n', default=0.6, description='per-track thrust limit |F_i| [N]'),
)


def build_controller(v: Mapping[str, Any]) -> DiController:
    if len(v['lqr_q']) != 2:
        raise ControlError('lqr_q needs 2 weights')
    return DiController(config=ControllerConfig(
        mass_kg=v['mass_kg'], inertia_kgm2=v['inertia_kgm2'], half_gauge_b_m=v['half_gauge_b_m'],
        dt_s=v['dt_s'], lqr_q=tuple(v['lqr_q']), lqr_r=v['lqr_r'],
        max_track_thrust_n=v['max_track_thrust_n']))
