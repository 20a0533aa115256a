"""Parameters of the DAC observer node and the cores they build (no rclpy).

Every default is defined once, in ``OBSERVER_SPECS``; the core configurations are built
from resolved values (:func:`default_values` gives tests the defaults). The stepper is
built in ``rover_observer.stepper`` (``build_observer_stepper``).
"""
from __future__ import annotations

from dataclasses import dataclass
from typing import Any, Mapping

from rover_common import paper
from rover_common.params import ParamSpec, resolve
from rover_observer.dac import (DacObserver, DetectorConfig, ObserverError, RoughTerrainDetector,
                                rotational_observer, translational_observer)


def P(name: str, default: Any, description: str, source: str = 'ours') -> ParamSpec:
    """One ParamSpec (positional shorthand for the tables below)."""
    return ParamSpec(name=name, default=default, description=description, source=source)


# ours: how many steps the command of step k-1 may come after odometry(k) before step k is
# computed with the last command seen (rover_observer.stepper.ObserverSequencer)
REORDER_WINDOW_STEPS = 10

OBSERVER_SPECS = (
    P('dt_s', paper.DT_S, 'sampling time dT [s] (Table II)', 'paper'),
    P('scenario_file', '',
      'scenario YAML (unused by this node; accepted for a uniform launch)'),
    P('mass_kg', paper.MASS_KG, 'rover mass m [kg] (Table I)', 'paper'),
    P('inertia_kgm2', paper.INERTIA_KGM2, 'yaw inertia J [kg m^2] (Table I)', 'paper'),
    P('observer_q', [1.0, 100.0, 1.0], 'dual-LQR state weights Q (Table IV)', 'paper'),
    P('observer_r', 1.0, 'dual-LQR output weight R (Table IV)', 'paper'),
    P('threshold_on_mps2', 0.4, 'detection threshold on |z_t1_hat| [m/s^2] (Table V z_bar)',
      'paper'),
    P('threshold_off_mps2', 0.35, 'release threshold on |z_t1_hat| (hysteresis) [m/s^2]'),
    P('samples_on', 2, 'consecutive samples above threshold to raise detection'),
    P('samples_off', 5, 'consecutive samples below release threshold to clear'),
    P('reorder_window_steps', REORDER_WINDOW_STEPS,
      'steps the command of step k-1 may come after odometry(k) (a replay, a loaded machine, '
      'a robot); beyond, step k holds the last command (counted as late)'),
)
del P

# The parameters that may change while the node runs (the detector's).
LIVE_PARAMS = frozenset({'threshold_on_mps2', 'threshold_off_mps2', 'samples_on',
                         'samples_off'})


def default_values() -> dict[str, Any]:
    """Return the resolved defaults of ``OBSERVER_SPECS`` (for tests)."""
    return resolve(OBSERVER_SPECS, {})


@dataclass
class ObserverCore:
    """The two DAC observers (eqs. 30, 31) and the rough-terrain detector."""

    translational: DacObserver
    rotational: DacObserver
    detector: RoughTerrainDetector


def detector_config(v: Mapping[str, Any]) -> DetectorConfig:
    """Build the detector's thresholds and dwell counts from resolved values."""
    return DetectorConfig(threshold_on_mps2=v['threshold_on_mps2'],
                          threshold_off_mps2=v['threshold_off_mps2'],
                          samples_on=v['samples_on'], samples_off=v['samples_off'])


def build_observer(v: Mapping[str, Any]) -> ObserverCore:
    """Build the observer cores from resolved values (raises ObserverError)."""
    if len(v['observer_q']) != 3:
        raise ObserverError('observer_q needs 3 weights')
    if v.get('reorder_window_steps', 0) < 0:
        raise ObserverError(f"reorder_window_steps must be an integer >= 0, "
                            f"got {v['reorder_window_steps']!r}")
    q, r = v['observer_q'], v['observer_r']
    return ObserverCore(
        translational_observer(dt_s=v['dt_s'], mass_kg=v['mass_kg'], q_diag=q, r=r),
        rotational_observer(dt_s=v['dt_s'], inertia_kgm2=v['inertia_kgm2'], q_diag=q, r=r),
        RoughTerrainDetector(config=detector_config(v)))
