"""Parameters of the EKF-SLAM node and the core they build (no rclpy).

Each default is defined once, in :data:`SLAM_SPECS`; the core's :class:`EkfSlamConfig` has
none and is built from resolved values (:func:`slam_config`, :func:`default_config`). The
stepper is built in ``rover_slam.stepper`` (``build_slam_stepper``).
"""
from __future__ import annotations

import dataclasses
import math
from typing import Any, Mapping

from rover_common import paper
from rover_common.params import ParamSpec, check_values, resolve
from rover_common.scenario import load_scenario
from rover_slam.filter import EkfSlam, EkfSlamConfig, EkfSlamError

SLAM_SPECS = (
    ParamSpec(name='dt_s', default=paper.DT_S, source='paper',
              description='sampling period T [s] (Table II)'),
    ParamSpec(name='scenario_file', default='',
              description='scenario YAML; its start overrides initial_pose'),
    ParamSpec(name='initial_pose', default=[1.0, 3.0, 0.0],
              description='initial pose estimate x [m], y [m] (Table II), psi [rad]'),
    ParamSpec(name='initial_pose_std', default=[0.001, 0.001, 0.001],
              description='initial pose std [m, m, rad]'),
    ParamSpec(name='process_noise_model', default='odometry',
              description="prediction noise Q_k: 'odometry' (ours: odometry noise through the "
                          "Jacobian of eq. 38 in (V, omega), plus model_error_std) or 'table3' "
                          "(paper: system_noise_var per step)"),
    ParamSpec(name='motion_discretization', default='midpoint',
              description="eq. 38 over [t_k-1, t_k]: 'midpoint' (ours: mean of the odometry at "
                          "t_k-1 and t_k, mid-interval heading) or 'euler' (paper: odometry and "
                          "heading at t_k-1)"),
    ParamSpec(name='linearization', default='first_estimates',
              description="where the Jacobians F (eq. 38) and H (eqs. 39-40) are evaluated: "
                          "'first_estimates' (ours: FEJ-EKF, Huang, Mourikis and Roumeliotis; "
                          "F from the previous prediction, H at each landmark's first estimate "
                          "and the predicted position) or 'current' (paper: standard EKF, at "
                          "the current estimate)"),
    ParamSpec(name='update_iterations', default=1,
              description="linearisations per range/bearing update: 1 (paper: the EKF) or more "
                          "(ours: the iterated EKF, re-linearising eqs. 39-40 at each iterate "
                          "until it stops moving; needs linearization 'current')"),
    ParamSpec(name='system_noise_var', default=[0.01 ** 2, 0.01 ** 2, (math.pi / 180.0) ** 2],
              source='paper',
              description="system noise variances per step [m^2, m^2, rad^2] (Table III); used "
                          "by process_noise_model 'table3'"),
    ParamSpec(name='odometry_noise_std', default=[0.002, 0.005],
              description="SLAM's model of the odometry noise sigma_V [m/s], sigma_omega [rad/s] "
                          "('odometry' profile; = the simulator's odom_*_std)"),
    ParamSpec(name='model_error_std', default=[1e-4, 3e-5, 3e-5],
              description="model-error floor of eq. 38, white: along-track, cross-track "
                          "[m/sqrt(s)], heading [rad/sqrt(s)] ('odometry' profile)"),
    ParamSpec(name='observation_noise_var', default=[0.01 ** 2, (math.pi / 180.0) ** 2],
              source='paper',
              description='observation noise variances [m^2, rad^2] (Table III, two entries)'),
    ParamSpec(name='association_gate', default=9.21,
              description='Mahalanobis d^2 gate to accept a match (chi2 2 dof 99%)'),
    ParamSpec(name='new_landmark_gate', default=40.0,
              description='min d^2 above which an observation starts a new landmark (~chi2 2 '
                          'dof, 1 - 2e-9; between the gates it is discarded)'),
    ParamSpec(name='confirm_sightings', default=3,
              description='sightings (creation included) after which a tentative landmark is '
                          'confirmed and published'),
    ParamSpec(name='tentative_timeout_scans', default=20,
              description='a tentative landmark not sighted for more scans than this is removed'),
    ParamSpec(name='merge_gate', default=9.21,
              description='two landmarks whose difference has Mahalanobis d^2 <= this are fused '
                          'into one (chi2 2 dof 99%; 0 = never)'),
    ParamSpec(name='max_landmarks', default=200, description='map size limit'),
    ParamSpec(name='max_detections_per_scan', default=64,
              description='at most this many detections of a scan are used, the nearest '
                          '(by range; the rest are counted, detections_truncated); 0 = all'),
    ParamSpec(name='max_detections_in_message', default=20_000,
              description='a landmark_detections message longer than this is dropped as bad '
                          'input (the node: a bound on hostile input, as many as a world '
                          'may hold, rover_common.limits)'),
)


def apply_scenario(values: Mapping[str, Any]) -> dict[str, Any]:
    """``values`` with the scenario file's start as ``initial_pose`` (when one is given)."""
    out = dict(values)
    if out.get('scenario_file'):
        out['initial_pose'] = list(load_scenario(out['scenario_file']).start)
    return out


def default_values() -> dict[str, Any]:
    """Return the resolved defaults of :data:`SLAM_SPECS` (no scenario)."""
    return resolve(SLAM_SPECS, {})


def slam_config(v: Mapping[str, Any]) -> EkfSlamConfig:
    """Build the core configuration from resolved values (scenario applied).

    Raises EkfSlamError naming the bad parameter.
    """
    check_values(SLAM_SPECS, v, EkfSlamError,
                 nonnegative_ints=('max_detections_per_scan', 'max_detections_in_message'))
    return EkfSlamConfig(
        process_noise_model=v['process_noise_model'],
        motion_discretization=v['motion_discretization'],
        linearization=v['linearization'], update_iterations=v['update_iterations'],
        system_noise_cov_diag=tuple(v['system_noise_var']),
        odometry_noise_std=tuple(v['odometry_noise_std']),
        model_error_std=tuple(v['model_error_std']),
        observation_noise_cov_diag=tuple(v['observation_noise_var']),
        initial_pose=tuple(v['initial_pose']),
        initial_pose_cov_diag=tuple(s * s for s in v['initial_pose_std']),
        association_gate=v['association_gate'], new_landmark_gate=v['new_landmark_gate'],
        max_landmarks=v['max_landmarks'], confirm_sightings=v['confirm_sightings'],
        tentative_timeout_scans=v['tentative_timeout_scans'], merge_gate=v['merge_gate'])


def default_config(**changes: Any) -> EkfSlamConfig:
    """Return the default configuration (:func:`default_values`) with ``changes``."""
    return dataclasses.replace(slam_config(default_values()), **changes)


def build_slam(v: Mapping[str, Any]) -> EkfSlam:
    """Build the EKF-SLAM filter from resolved values (scenario applied)."""
    return EkfSlam(config=slam_config(v))
