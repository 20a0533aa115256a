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
from typing import Any, Mapping, Sequence

from rover_bringup.metrics import summarize
from rover_common import codec
from rover_common.run_end import GOAL_SETTLE_S
from rover_control.settings import build_controller
from rover_guidance import settings as guidance_settings
from rover_guidance.settings import build_guidance
from rover_observer.settings import build_observer
from rover_observer.stepper import ObserverStepper
from rover_sim import settings as sim_settings
from rover_sim.dynamics import measure_odometry, thrusts_from_force_moment
from rover_sim.sensor import in_dropout
from rover_sim.settings import ODOMETRY_STREAM, SENSOR_STREAM, build_sensor, build_sim, rng_stream
from rover_slam import settings as slam_settings
from rover_slam.settings import build_slam
from rover_slam.stepper import slam_step

__all__ = ['COV_FIELDS', 'GOAL_SETTLE_S', 'RunResult', 'TRAJECTORY_FIELDS', 'format_summary',
           'make_row', 'run', 'write_trajectory']


@dataclass
class RunResult:
    summary: dict[str, Any]
    rows: list[dict[str, float]] = field(default_factory=list)


TRAJECTORY_FIELDS = ('t_s', 'x_m', 'y_m', 'psi_rad', 'v_mps', 'omega_radps', 'x_est_m', 'y_est_m',
                     'psi_est_rad', 'z_t1_hat', 'z_r1_hat', 'detected', 'x_c_m', 'y_c_m',
                     'psi_c_rad', 'v_x_mps', 'v_y_mps', 'u_c_n', 'm_c_nm', 'landmarks_mapped',
                     'p_xx', 'p_xy', 'p_xpsi', 'p_yy', 'p_ypsi', 'p_psipsi')
# The SLAM pose covariance entries of a row, in the order of make_row's ``est_cov``.
COV_FIELDS = TRAJECTORY_FIELDS[-6:]


def make_row(*, t: float, state: Any, est: tuple[float, float, float], z_t1_hat: float, z_r1_hat: float,
             detected: bool, setpoint: tuple[float, float, float], velocity: tuple[float, float],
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
            'v_x_mps': velocity[0], 'v_y_mps': velocity[1], 'u_c_n': thrust[0], 'm_c_nm': thrust[1],
            'landmarks_mapped': float(landmarks)}
    row.update(zip(COV_FIELDS, (float(c) for c in est_cov)))
    return row


def run(values: Mapping[str, Mapping[str, Any]], *, max_steps: int | None = None,
        keep_rows: bool = True, progress: bool = False) -> RunResult:
    """Run one scenario headless; ``values`` from :func:`resolve_all`."""
    sim_v, sim_scenario = sim_settings.apply_scenario(values['simulator'])
    sensor_v, sensor_scenario = sim_settings.apply_scenario(values['range_bearing_sensor'])
    dropouts = sensor_scenario.landmark_dropouts if sensor_scenario is not None else ()
    guidance_v = guidance_settings.apply_scenario(values['potential_guidance'])
    slam_v = slam_settings.apply_scenario(values['ekf_slam'])
    sim = build_sim(sim_v)
    sensor = build_sensor(sensor_v)
    observer = ObserverStepper(build_observer(values['dac_observer']))
    slam = build_slam(slam_v)
    guidance = build_guidance(guidance_v)
    controller = build_controller(values['di_controller'])
    dt = sim.dt_s
    odom_rng = rng_stream(sim_v['seed'], ODOMETRY_STREAM)
    sensor_rng = rng_stream(sensor_v['seed'], SENSOR_STREAM)
    goal = guidance.config.goal_x_m, guidance.config.goal_y_m
    tol = guidance.config.goal_tolerance_m

    state = sim.start
    prev_obs_input: tuple[float, float, float, float] | None = None
    prev_odom: tuple[float, float] | None = None
    n_steps = int(math.floor(sim_v['duration_s'] / dt + 1e-9))
    if max_steps is not None:
        n_steps = min(n_steps, max_steps)
    rows: list[dict[str, float]] = []
    goal_t = None
    wall0 = time.perf_counter()
    for k in range(n_steps + 1):
        t = codec.step_time_ns(k, dt) * 1e-9
        # 1. simulator outputs at t_k
        odom = measure_odometry(state, sim.odometry_noise, odom_rng)
        truth_psi = codec.yaw_through_quaternion(state.psi_rad)
        # 2. sensor
        dets = ([] if in_dropout(t, dropouts)
                else sensor.observe(state.x_m, state.y_m, truth_psi, sensor_rng))
        obs = [codec.range_bearing_through_point(d.range_m, d.bearing_rad) for d in dets]
        # 3. observer
        o = observer.step(prev_obs_input)
        # 4. SLAM
        # the SLAM node predicts over the stamp difference in integer ns: do exactly the same
        slam_step(slam, previous_odometry=prev_odom,
                  dt_s=(codec.step_time_ns(k, dt) - codec.step_time_ns(k - 1, dt)) / 1e9,
                  observations=obs, odometry=(odom.speed_mps, odom.yaw_rate_radps))
        est = slam.pose
        pc = slam.pose_cov
        est_cov = (pc[0, 0], pc[0, 1], pc[0, 2], pc[1, 1], pc[1, 2], pc[2, 2])
        est_psi = codec.yaw_through_quaternion(float(est[2]))
        lms = [(float(a), float(b)) for a, b in slam.landmarks]
        # 5. guidance
        g = guidance.step(x_m=float(est[0]), y_m=float(est[1]), psi_rad=est_psi, landmarks_xy=lms,
                          z_t1_hat=o.z_t1_hat, detected=o.detected)
        psi_c = codec.yaw_through_quaternion(g.psi_c_rad)
        hold = g.v_x_mps == 0.0 and g.v_y_mps == 0.0
        # 6. controller
        cmd = controller.compute(x_m=float(est[0]), y_m=float(est[1]), psi_rad=est_psi,
                                 speed_mps=odom.speed_mps, yaw_rate_radps=odom.yaw_rate_radps,
                                 x_c_m=g.x_c_m, y_c_m=g.y_c_m, psi_c_rad=psi_c,
                                 z_t1_hat=o.z_t1_hat, z_r1_hat=o.z_r1_hat, hold=hold)
        u_c, m_c = codec.wrench_to_thrust(*codec.thrust_to_wrench(cmd.u_c_n, cmd.m_c_nm))
        rows.append(make_row(t=t, state=state._replace(psi_rad=truth_psi), est=(float(est[0]), float(est[1]), est_psi),
                             z_t1_hat=o.z_t1_hat, z_r1_hat=o.z_r1_hat, detected=o.detected,
                             setpoint=(g.x_c_m, g.y_c_m, psi_c), velocity=(g.v_x_mps, g.v_y_mps),
                             thrust=(u_c, m_c), landmarks=len(lms), est_cov=est_cov))
        if progress and k % 500 == 0:
            print(f'[headless] t={t:7.2f} s  goal distance={math.hypot(state.x_m - goal[0], state.y_m - goal[1]):5.2f} m',
                  file=sys.stderr)
        if hold and goal_t is None:
            goal_t = t
        if goal_t is not None and t - goal_t >= GOAL_SETTLE_S:
            break  # goal reached and the rover has come to rest
        # 7. simulator integrates with this command
        prev_obs_input = (odom.speed_mps, odom.yaw_rate_radps, u_c, m_c)
        prev_odom = (odom.speed_mps, odom.yaw_rate_radps)
        state = sim.dynamics.step(state, thrusts_from_force_moment(
            u_c_n=u_c, m_c_nm=m_c, half_gauge_b_m=sim.dynamics.rover.half_gauge_b_m), dt)
    wall = time.perf_counter() - wall0
    summary = summarize(rows, sim=sim, goal=goal, tolerance_m=tol,
                        scenario=sim_scenario.name if sim_scenario else 'params', seed=sim_v['seed'],
                        mode=guidance.config.mode.value, landmarks_true=len(sensor.landmarks), wall_s=wall,
                        sensor=sensor, final_landmarks=lms)
    if not keep_rows:
        rows = []
    return RunResult(summary, rows)


def format_summary(s: Mapping[str, Any]) -> str:
    def f(v: Any, unit: str = '') -> str:
        return 'never' if v is None else (f'{v:.2f}{unit}' if isinstance(v, float) else f'{v}{unit}')
    failed = [k for k, ok in s.get('success_checks', {}).items() if not ok]
    nees = s.get('nees_mean')
    lines = [
        f"scenario {s['scenario']} (seed {s['seed']}, avoidance {s['avoidance_mode']})",
        f"  SUCCESS (by truth):      {'yes' if s.get('success') else 'NO'}"
        + (f" (failed: {', '.join(failed)})" if failed else ''),
        f"  goal reached (estimate): {'yes' if s['goal_reached'] else 'NO'} at {f(s['goal_reached_time_s'], ' s')}"
        f" (tolerance {s['goal_tolerance_m']} m; final true distance {s['final_true_distance_to_goal_m']:.3f} m)",
        f"  SLAM final error:        {s.get('slam_final_position_error_m', math.nan):.3f} m;"
        f" mean NEES {f(nees)} (95 % band {s['nees_band_95'][0]:.2f}-{s['nees_band_95'][1]:.2f})"
        if 'nees_band_95' in s else '  SLAM final error:        n/a',
        f"  first detection:         {f(s['first_detection_time_s'], ' s')}",
        f"  detections (onsets):     {s['detections']}, false on normal ground: {s['false_detections_on_normal_ground']}",
        f"  inside rough regions:    {s['time_in_rough_s']:.2f} s, max depth {s['max_depth_in_rough_m']:.3f} m;"
        f" past the region {f(s['avoidance_time_s'], ' s')} after the first detection",
        f"  SLAM pose RMSE:          {s['slam_position_rmse_m']:.4f} m, {math.degrees(s['slam_heading_rmse_rad']):.3f} deg"
        f" ({s['landmarks_mapped']} landmarks mapped of {s['landmarks_true']},"
        f" {f(s.get('landmarks_seen'))} seen, {f(s.get('duplicate_landmarks'))} duplicates)",
        f"  simulated {s['sim_time_s']:.2f} s in {s['wall_time_s']:.3f} s wall"
        + (f" ({s['realtime_factor']:.0f}x real time)" if s.get('realtime_factor') else ''),
    ]
    return '\n'.join(lines)


def write_trajectory(path: str | Path, rows: Sequence[Mapping[str, float]]) -> None:
    with open(path, 'w', newline='') as fh:
        w = csv.DictWriter(fh, fieldnames=TRAJECTORY_FIELDS)
        w.writeheader()
        for r in rows:
            w.writerow({k: repr(float(r[k])) for k in TRAJECTORY_FIELDS})


