"""Parameters of the DI controller node and the core they build (no rclpy).

Each default is defined once, in :data:`CONTROLLER_SPECS`; the core's
:class:`ControllerConfig` has none and is built from resolved values
(:func:`controller_config`, :func:`default_config`). The stepper is built in
``rover_control.stepper`` (``build_controller_stepper``).
"""
from __future__ import annotations

import dataclasses
from typing import Any, Mapping

from rover_common import paper
from rover_common.params import ParamSpec, resolve
from rover_control.di import ControlError, ControllerConfig, DiController

CONTROLLER_SPECS = (
    ParamSpec(name='dt_s', default=paper.DT_S, source='paper',
              description='control period [s] (Table II)'),
    ParamSpec(name='scenario_file', default='',
              description='scenario YAML (unused by this node; accepted for a uniform launch)'),
    ParamSpec(name='mass_kg', default=paper.MASS_KG, source='paper',
              description='rover mass m [kg] (Table I)'),
    ParamSpec(name='inertia_kgm2', default=paper.INERTIA_KGM2, source='paper',
              description='yaw inertia J [kg m^2] (Table I)'),
    ParamSpec(name='half_gauge_b_m', default=paper.HALF_GAUGE_B_M, source='paper',
              description='half track gauge b [m] (Table I)'),
    ParamSpec(name='lqr_q', default=[100.0, 100.0], source='paper',
              description='LQR state weights Q (Table II), discrete LQR'),
    ParamSpec(name='lqr_r', default=1.0, source='paper',
              description='LQR input weight R (Table II)'),
    ParamSpec(name='max_track_thrust_n', default=0.6,
              description='per-track thrust limit |F_i| [N]'),
    ParamSpec(name='watchdog_periods', default=0,
              description='real-time safety watchdog: no complete input set for this many '
                          'control periods of wall time -> zero thrust (0 = off; the launcher '
                          'sets 3 in real-time mode)'),
)


def default_values() -> dict[str, Any]:
    """Return the resolved defaults of :data:`CONTROLLER_SPECS`."""
    return resolve(CONTROLLER_SPECS, {})


def controller_config(v: Mapping[str, Any]) -> ControllerConfig:
    """Build the core configuration from resolved values; raises ControlError."""
    if len(v['lqr_q']) != 2:
        raise ControlError(f'lqr_q needs 2 numbers, got {len(v["lqr_q"])}')
    if v['watchdog_periods'] < 0:
        raise ControlError(f'watchdog_periods must be an integer >= 0, '
                           f'got {v["watchdog_periods"]!r}')
    return ControllerConfig(
        mass_kg=v['mass_kg'], inertia_kgm2=v['inertia_kgm2'], half_gauge_b_m=v['half_gauge_b_m'],
        dt_s=v['dt_s'], lqr_q=tuple(v['lqr_q']), lqr_r=v['lqr_r'],
        max_track_thrust_n=v['max_track_thrust_n'])


def default_config(**changes: Any) -> ControllerConfig:
    """Return the default configuration (:func:`default_values`) with ``changes``."""
    return dataclasses.replace(controller_config(default_values()), **changes)


def build_controller(v: Mapping[str, Any]) -> DiController:
    """Build the DI controller from resolved values."""
    return DiController(config=controller_config(v))
