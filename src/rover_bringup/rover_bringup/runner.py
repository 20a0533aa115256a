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
import os
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any, Callable, Iterable, Mapping, TextIO

from rover_bringup.metrics import RunMetrics, scoring_context
from rover_bringup.run.assembler import (COV_FIELDS, TRAJECTORY_FIELDS, StepLog, make_row,
                                         row_from_values)
from rover_common import graph, messages
from rover_common.messages import Thrust
from rover_common.run_end import GOAL_SETTLE_S

__all__ = ['COV_FIELDS', 'GOAL_SETTLE_S', 'PROGRESS_EVERY_S', 'RunResult', 'TRAJECTORY_FIELDS',
           'TrajectoryWriter', 'format_summary', 'make_row', 'progress_line', 'row_from_values',
           'run', 'write_trajectory']


PROGRESS_EVERY_S = 5.0  # ours: wall time between two progress lines of a long run [s]


@dataclass
class RunResult:
    """A run's summary (``metrics.summarize``) and its trajectory rows (if kept)."""

    summary: dict[str, Any]
    rows: list[dict[str, float]] = field(default_factory=list)
    end_kind: str | None = None   # RunEnd.kind ('goal', 'duration', ...); None: max_steps stop


def run(values: Mapping[str, Mapping[str, Any]], *, max_steps: int | None = None,
        keep_rows: bool = True, progress: bool = False,
        progress_every_s: float = PROGRESS_EVERY_S, progress_file: TextIO | None = None,
        on_row: Callable[[dict[str, float]], None] | None = None) -> RunResult:
    """Run one scenario headless: the graph's steppers chained per step.

    ``values`` come from :func:`rover_bringup.config.resolve_all`.
    Every value crosses its topic's codec (``messages.roundtrip``), as it does in the graph.

    Memory: the summary is computed as the rows come (``metrics.RunMetrics``), so with
    ``keep_rows=False`` no row is held and a run's memory does not grow with its steps;
    ``on_row`` takes every row as it is made (e.g. :meth:`TrajectoryWriter.write`). With
    ``keep_rows`` (the default, for tests and callers that want them) the rows are returned.
    ``progress``: a line to ``progress_file`` (stderr) every ``progress_every_s`` of wall time
    (sim time, steps, distance to the goal); a run shorter than that prints none.
    ``max_steps``: stop after step ``max_steps`` (``max_steps + 1`` rows).
    """
    core = {name: entry.build_stepper(values[name]) for name, entry in graph.NODES.items()}
    sim, sensor, observer = core['simulator'], core['range_bearing_sensor'], core['dac_observer']
    slam, guidance, controller = (core['ekf_slam'], core['potential_guidance'],
                                  core['di_controller'])
    rt = messages.roundtrip
    context = scoring_context(values, core)
    goal = context['goal']
    metrics = RunMetrics(**context)
    # rows and the end rule, as the monitor's
    log = StepLog(sim.duration_s, sim.dt_s, goal=goal, no_progress_s=sim.no_progress_s,
                  keep_rows=keep_rows,
                  sinks=(metrics.add,) if on_row is None else (metrics.add, on_row))
    previous_thrust: Thrust | None = None
    wall0 = time.perf_counter()
    next_progress = wall0 + progress_every_s
    k = 0
    try:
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
            g = guidance.step(t, pose, landmarks, disturbance, rough)  # 5.
            setpoint, velocity = rt('setpoint', t, g.setpoint), rt('velocity', t, g.velocity)
            thrust = rt('thrust', t, controller.step(t, pose.pose, setpoint, velocity,
                                                     disturbance, odom))  # 6.
            ended = log.take(t, {'ground_truth': truth, 'ground_truth_twist': twist,
                                 'slam_pose': pose, 'slam_landmarks': landmarks,
                                 'disturbance': disturbance, 'rough_terrain': rough,
                                 'setpoint': setpoint, 'velocity': velocity, 'thrust': thrust})
            k += 1
            if progress and (now := time.perf_counter()) >= next_progress:
                next_progress = now + progress_every_s
                print(progress_line(t, k, math.hypot(truth.x_m - goal[0], truth.y_m - goal[1]),
                                    sim.duration_s, now - wall0),
                      file=progress_file or sys.stderr, flush=True)
            if ended or (max_steps is not None and k > max_steps):
                break
            previous_thrust = thrust
            sim.advance(thrust)  # 7. integrate [t_k, t_k+1] holding the command
        summary = metrics.summary(wall_s=time.perf_counter() - wall0,
                                  final_landmarks=log.final_landmarks, end_reason=log.reason)
    finally:
        metrics.open_speeds.close()
    return RunResult(summary, log.rows if keep_rows else [], log.end.kind)


def progress_line(t_ns: int, steps: int, goal_distance_m: float, duration_s: float,
                  wall_s: float) -> str:
    """Return one progress line of a headless run: sim time, steps, true distance to the goal."""
    t = t_ns * 1e-9
    rate = f', {steps / wall_s:.0f} steps/s' if wall_s > 0 else ''
    return (f'[headless] t={t:.2f} s of {duration_s:.2f} s ({100.0 * t / duration_s:.0f} %),'
            f' {steps} steps, goal distance {goal_distance_m:.2f} m{rate}')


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
        f"  ended by:                {s.get('end_reason') or 'n/a'}"
        f" (longest without progress {f(s.get('longest_without_progress_s'), ' s')})",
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


class TrajectoryWriter:
    """Streams trajectory rows to the CSV file ``path`` (TRAJECTORY_FIELDS header), row by row.

    Rows go to ``PATH.part``; :meth:`close` renames it to ``path``, :meth:`discard` removes
    it, so a run that fails leaves no trajectory (as before streaming). A ``path`` that exists
    and is not a regular file (``/dev/stdout``, a FIFO) is written directly. As a context
    manager it closes on success and discards on an exception.
    """

    def __init__(self, path: str | Path) -> None:
        self.path = Path(path)
        direct = self.path.exists() and not self.path.is_file()
        self.part = self.path if direct else self.path.with_name(self.path.name + '.part')
        self._fh: TextIO | None = open(self.part, 'w', newline='')
        self._writer = csv.DictWriter(self._fh, fieldnames=TRAJECTORY_FIELDS)
        self._writer.writeheader()
        self.rows = 0  # rows written

    def write(self, row: Mapping[str, float]) -> None:
        """Append one row."""
        self._writer.writerow({k: repr(float(row[k])) for k in TRAJECTORY_FIELDS})
        self.rows += 1

    def close(self) -> None:
        """Finish the file: flush, close, rename ``PATH.part`` to ``path``."""
        if self._fh is not None:
            self._fh.close()
            self._fh = None
            if self.part != self.path:
                os.replace(self.part, self.path)

    def discard(self) -> None:
        """Drop the partial file."""
        if self._fh is not None:
            self._fh.close()
            self._fh = None
            if self.part != self.path:
                self.part.unlink(missing_ok=True)

    def __enter__(self) -> TrajectoryWriter:
        return self

    def __exit__(self, exc_type: Any, *_: Any) -> None:
        if exc_type is None:
            self.close()
        else:
            self.discard()


def write_trajectory(path: str | Path, rows: Iterable[Mapping[str, float]]) -> None:
    """Write ``rows`` to the CSV file ``path`` with the TRAJECTORY_FIELDS header."""
    with TrajectoryWriter(path) as w:
        for r in rows:
            w.write(r)
