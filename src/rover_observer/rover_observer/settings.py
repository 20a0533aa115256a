"""Parameters of the DAC observer node and the cores they build (no rclpy)."""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from rover_common.params import ParamSpec
from rover_observer.dac import (DacObserver, DetectorConfig, RoughTerrainDetector, ObserverError,
                                rotational_observer, translational_observer)

OBSERVER_SPECS = (
    ParamSpec(name='dt_s', default=0.09, source='paper', description='sampling time dT [s] (Table II)'),
    ParamSpec(name='scenario_file', default='', description='scenario YAML (unused by this node; accepted for a uniform launch)'),
    ParamSpec(name='mass_kg', default=0.480, source='paper', description='rover mass m [kg] (Table I)'),
    ParamSpec(name='inertia_kgm2', default=0.00594, source='paper', description='yaw inertia J [kg m^2] (Table I)'),
    ParamSpec(name='observer_q', default=[1.0, 100.0, 1.0], source='paper', description='dual-LQR state weights Q (Table IV)'),
    ParamSpec(name='observer_r', default=1.0, source='paper', description='dual-LQR output weight R (Table IV)'),
    ParamSpec(name='threshold_on_mps2', default=0.4, source='paper', description='detection threshold on |z_t1_hat| [m/s^2] (Table V z_bar)'),
    ParamSpec(name='threshold_off_mps2', default=0.35, description='release threshold on |z_t1_hat| (hysteresis) [m/s^2]'),
    ParamSpec(name='samples_on', default=2, description='consecutive samples above threshold to raise detection'),
    ParamSpec(name='samples_off', default=5, description='consecutive samples below release threshold to clear'),
)


@dataclass
class ObserverCore:
    translational: DacObserver
    rotational: DacObserver
    detector: RoughTerrainDetector


def build_observer(v: Mapping[str, Any]) -> ObserverCore:
    if len(v['observer_q']) != 3:
        raise ObserverError('observer_q needs 3 weights')
    return ObserverCore(
        translational_observer(dt_s=v['dt_s'], mass_kg=v['mass_kg'], q_diag=v['observer_q'], r=v['observer_r']),
        rotational_observer(dt_s=v['dt_s'], inertia_kgm2=v['inertia_kgm2'], q_diag=v['observer_q'], r=v['observer_r']),
        RoughTerrainDetector(config=DetectorConfig(threshold_on_mps2=v['threshold_on_mps2'],
                                                   threshold_off_mps2=v['threshold_off_mps2'],
                                                   samples_on=v['samples_on'], samples_off=v['samples_off'])))
