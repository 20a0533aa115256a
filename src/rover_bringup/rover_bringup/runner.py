"""Headless runner: the graph's steppers chained in the graph's order, without ROS.

Per control step k (stamp t_k = k dT), exactly as the node graph does it:

1. simulator: publishes the true pose and the track odometry measured at t_k;
2. sensor: range/bearing of visible landmarks from the true pose (eqs. 39-40);
3. observer: advances eqs. (30)-(31) with step k-1's odometry and command, detects;
4. EKF-SLAM: predicts with step k-1's odometry (eq. 38), updates with z(k);
5. guidance: potentials from the SLAM pose/map and the observer (eqs. 21-36);
6. controller: DI + LQR (eqs. 13, 19) -> (U_c, M_c);
7. simulator: integrates eqs. (1)-(2) over [t_k, t_k+1] holding that command.

Every value that crosses a message in the graph goes through the same conversion here
(``rover_common.codec``), so the trajectories agree to the last bit.
"""
from __future__ import annotations

import csv
import math
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Mapping, NamedTuple, Sequence

from rover_bringup.metrics import scoring_context, summarize
from rover_common import graph, messages
from rover_common.messages import (Disturbance, Pose2D, RoughTerrain, SlamPose, Thrust,
                                   TruthTwist, Velocity)
from rover_common.run_end import GOAL_SETTLE_S, RunEnd

__all__ = ['COV_FIELDS', 'GOAL_SETTLE_S', 'RunResult', 'TRAJECTORY_FIELDS', 'format_summary',
           'make_row', 'row_from_values', 'run', 'write_trajectory']


@dataclass
class RunResult:
    """A run's summary (``metrics.summarize``) and its trajectory rows."""

    summary: dict[str, Any]
    rows: list[dict[str, float]] = field(default_factory=list)


TRAJECTORY_FIELDS = ('t_s', 'x_m', 'y_m', 'psi_rad', 'v_mps', 'omega_radps', 'x_est_m', 'y_est_m',
                     'psi_est_rad', 'z_t1_hat', 'z_r1_hat', 'detected', 'x_c_m', 'y_c_m',
                     'psi_c_rad', 'v_x_mps', 'v_y_mps', 'u_c_n', 'm_c_nm', 'landmarks_mapped',
                     'p_xx', 'p_xy', 'p_xpsi', 'p_yy', 'p_ypsi', 'p_psipsi')
# The SLAM pose covariance entries of a row, in the order of make_row's ``est_cov``.
COV_FIELDS = TRAJECTORY_FIELDS[-6:]


def make_row(*, t: float, state: Any, est: tuple[float, float, float], z_t1_hat: float,
             z_r1_hat: float, detected: bool, setpoint: tuple[float, float, float],
             velocity: tuple[float, float],
             thrust: tuple[float, float], landmarks: int,
             est_cov: Sequence[float]) -> dict[str, float]:
    """One trajectory row; the launcher builds the same rows from the graph's topics.

    ``est_cov`` is the SLAM pose covariance as (xx, xy, xpsi, yy, ypsi, psipsi).
    """
    row = {'t_s': t, 'x_m': state.x_m, 'y_m': state.y_m, 'psi_rad': state.psi_rad,
            'v_mps': state.v_mps, 'omega_radps': state.omega_radps,
            'x_est_m': est[0], 'y_est_m': est[1], 'psi_est_rad': est[2],
            'z_t1_hat': z_t1_hat, 'z_r1_hat': z_r1_hat, 'detected': float(detected),
            'x_c_m': setpoint[0], 'y_c_m': setpoint[1], 'psi_c_rad': setpoint[2],
            'v_x_mps': velocity[0], 'v_y_mps': velocity[1],
            'u_c_n': thrust[0], 'm_c_nm': thrust[1],
            'landmarks_mapped': float(landmarks)}
    row.update(zip(COV_FIELDS, (float(c) for c in est_cov)))
    return row


def row_from_values(t_ns: int, *, truth: Pose2D, twist: TruthTwist, pose: SlamPose,
                    disturbance: Disturbance, rough: RoughTerrain, setpoint: Pose2D,
                    velocity: Velocity, thrust: Thrust, landmarks: int) -> dict[str, float]:
    """Return the row of step ``t_ns`` from its topics' values (as the subscribers read them)."""
    return make_row(t=t_ns * 1e-9, state=_Truth(*truth, *twist), est=tuple(pose.pose),
                    z_t1_hat=disturbance.z_t1_hat, z_r1_hat=disturbance.z_r1_hat,
                    detected=rough.detected, setpoint=tuple(setpoint), velocity=tuple(velocity),
                    thrust=tuple(thrust), landmarks=landmarks, est_cov=pose.cov)


class _Truth(NamedTuple):
    x_m: float
    y_m: float
    psi_rad: float
    v_mps: float
    omega_radps: float


def run(values: Mapping[str, Mapping[str, Any]], *, max_steps: int | None = None,
        keep_rows: bool = True, progress: bool = False) -> RunResult:
    """Run one scenario headless: the graph's steppers chained per step.

    ``values`` come from :func:`rover_bringup.config.resolve_all`.
    Every value crosses its topic's codec (``messages.roundtrip``), as it does in the graph.
    """
    core = {name: entry.build_stepper(values[name]) for name, entry in graph.NODES.items()}
    sim, sensor, observer = core['simulator'], core['range_bearing_sensor'], core['dac_observer']
    slam, guidance, controller = (core['ekf_slam'], core['potential_guidance'],
                                  core['di_controller'])
    rt = messages.roundtrip
    end = RunEnd(sim.duration_s, sim.dt_s)
    context = scoring_context(values, core)
    goal = context['goal']
    rows: list[dict[str, float]] = []
    previous_thrust: Thrust | None = None
    wall0 = time.perf_counter()
    k = 0
    while True:
        out = sim.outputs()  # 1. the simulator at t_k
        t = out.t_ns
        truth, odom = rt('ground_truth', t, out.truth), rt('odometry', t, out.odometry)
        twist = rt('ground_truth_twist', t, out.truth_twist)
        detections = rt('landmark_detections', t, sensor.step(t, truth))  # 2.
        o = observer.step(t, odom, previous_thrust)  # 3.
        disturbance = rt('disturbance', t, o.disturbance)
        rough = rt('rough_terrain', t, o.rough_terrain)
        s = slam.step(t, odom, detections)  # 4.
        if not s.finite:  # the node would stop publishing: the graph stalls there
            raise ValueError(f'EKF-SLAM estimate became non-finite at t={t * 1e-9:.2f} s')
        pose = rt('slam_pose', t, s.pose)
        landmarks = rt('slam_landmarks', t, s.landmarks)
        g = guidance.step(t, pose.pose, landmarks, disturbance, rough)  # 5.
        setpoint, velocity = rt('setpoint', t, g.setpoint), rt('velocity', t, g.velocity)
        thrust = rt('thrust', t, controller.step(t, pose.pose, setpoint, velocity, disturbance,
                                                 odom))  # 6.
        rows.append(row_from_values(t, truth=truth, twist=twist, pose=pose,
                                    disturbance=disturbance, rough=rough, setpoint=setpoint,
                                    velocity=velocity, thrust=thrust, landmarks=len(landmarks)))
        if progress and k % 500 == 0:
            d = math.hypot(truth.x_m - goal[0], truth.y_m - goal[1])
            print(f'[headless] t={t * 1e-9:7.2f} s  goal distance={d:5.2f} m', file=sys.stderr)
        k += 1
        if end.update(t, velocity.hold) or (max_steps is not None and k > max_steps):
            break
        previous_thrust = thrust
        sim.advance(thrust)  # 7. integrate [t_k, t_k+1] holding the command
    summary = summarize(rows, **context, wall_s=time.perf_counter() - wall0,
                        final_landmarks=list(landmarks))
    return RunResult(summary, rows if keep_rows else [])


def format_summary(s: Mapping[str, Any]) -> str:
    """Return the human-readable summary of the run summary ``s``."""
    def f(v: Any, unit: str = '') -> str:
        return ('never' if v is None
                else (f'{v:.2f}{unit}' if isinstance(v, float) else f'{v}{unit}'))
    failed = [k for k, ok in s.get('success_checks', {}).items() if not ok]
    nees = s.get('nees_mean')
    lines = [
        f"scenario {s['scenario']} (seed {s['seed']}, avoidance {s['avoidance_mode']})",
        f"  SUCCESS (by truth):      {'yes' if s.get('success') else 'NO'}"
        + (f" (failed: {', '.join(failed)})" if failed else ''),
        f"  goal reached (estimate): {'yes' if s['goal_reached'] else 'NO'}"
        f" at {f(s['goal_reached_time_s'], ' s')}"
        f" (tolerance {s['goal_tolerance_m']} m;"
        f" final true distance {s['final_true_distance_to_goal_m']:.3f} m)",
        f"  SLAM final error:        {s.get('slam_final_position_error_m', math.nan):.3f} m;"
        f" mean NEES {f(nees)}"
        f" (95 % band {s['nees_band_95'][0]:.2f}-{s['nees_band_95'][1]:.2f})"
        if 'nees_band_95' in s else '  SLAM final error:        n/a',
        f"  first detection:         {f(s['first_detection_time_s'], ' s')}",
        f"  detections (onsets):     {s['detections']},"
        f" false on normal ground: {s['false_detections_on_normal_ground']}",
        f"  inside rough regions:    {s['time_in_rough_s']:.2f} s,"
        f" max depth {s['max_depth_in_rough_m']:.3f} m;"
        f" past the region {f(s['avoidance_time_s'], ' s')} after the first detection",
        f"  SLAM pose RMSE:          {s['slam_position_rmse_m']:.4f} m,"
        f" {math.degrees(s['slam_heading_rmse_rad']):.3f} deg"
        f" ({s['landmarks_mapped']} landmarks mapped of {s['landmarks_true']},"
        f" {f(s.get('landmarks_seen'))} seen, {f(s.get('duplicate_landmarks'))} duplicates)",
        f"  simulated {s['sim_time_s']:.2f} s in {s['wall_time_s']:.3f} s wall"
        + (f" ({s['realtime_factor']:.0f}x real time)" if s.get('realtime_factor') else ''),
    ]
    return '\n'.join(lines)


def write_trajectory(path: str | Path, rows: Sequence[Mapping[str, float]]) -> None:
    """Write ``rows`` to the CSV file ``path`` with the TRAJECTORY_FIELDS header."""
    with open(path, 'w', newline='') as fh:
        w = csv.DictWriter(fh, fieldnames=TRAJECTORY_FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: repr(float(r[k])) for k in TRAJECTORY_FIELDS})


