"""Step rows from stamped values (pure: no rclpy).

Three parts, from the inside out:

* :func:`make_row` / :func:`row_from_values` -- one trajectory row of step t_k from the values
  of its topics (``rover_common.graph.MONITOR_INPUTS``), as the subscribers read them;
* :class:`StepLog` -- the complete steps of a run in stamp order: their rows, the detection
  onsets, the final map and the end rule (``rover_common.run_end.RunEnd``). The headless
  runner and the launcher's monitor both log their steps here, so both build the same rows
  and end on the same step;
* :class:`StepAssembler` -- the stamp-keyed assembly of a *passive* observer (the launcher's
  monitor): values grouped by exact stamp, complete steps taken in stamp order, a step that
  can no longer complete given up and counted.

Why the monitor does not use ``rover_common.sync.ExactTimeSynchronizer`` (the nodes' matcher):
a node takes its inputs in the causal order of the chain, so when a newer group completes
an older incomplete one is dead and dropped at once. A passive observer of several writers
has no such order (messages of step k+1 may arrive before the last one of step k), so it must
keep every incomplete step until it is *known* lost: a later step is complete (every writer
has moved past it: each writer delivers in stamp order) and stayed so for ``grace_s`` of wall
time (a writer that publishes a step late, as the controller's real-time watchdog can, gets
that long). The headless runner needs no assembly at all: it computes each step's values in
order, so it logs them straight into a :class:`StepLog`.
"""
from __future__ import annotations

import math
from typing import Any, Callable, Mapping, NamedTuple, Sequence

from rover_common.messages import (Disturbance, Pose2D, RoughTerrain, SlamPose, Thrust,
                                   TruthTwist, Velocity)
from rover_common.run_end import RunEnd
from rover_guidance.goal_claim import radius95_m

TRAJECTORY_FIELDS = ('t_s', 'x_m', 'y_m', 'psi_rad', 'v_mps', 'omega_radps', 'x_est_m', 'y_est_m',
                     'psi_est_rad', 'z_t1_hat', 'z_r1_hat', 'detected', 'x_c_m', 'y_c_m',
                     'psi_c_rad', 'v_x_mps', 'v_y_mps', 'u_c_n', 'm_c_nm', 'landmarks_mapped',
                     'p_xx', 'p_xy', 'p_xpsi', 'p_yy', 'p_ypsi', 'p_psipsi', 'goal_status')
# The SLAM pose covariance entries of a row, in the order of make_row's ``est_cov``.
COV_FIELDS = TRAJECTORY_FIELDS[-7:-1]
# ours: wall time a step known to be lost (a later step is complete) is still waited for
LOST_STEP_GRACE_S = 1.0

Step = tuple[int, dict[str, Any]]  # (stamp [ns], topic key -> value)


def make_row(*, t: float, state: Any, est: tuple[float, float, float], z_t1_hat: float,
             z_r1_hat: float, detected: bool, setpoint: tuple[float, float, float],
             velocity: tuple[float, ...],
             thrust: tuple[float, float], landmarks: int,
             est_cov: Sequence[float]) -> dict[str, float]:
    """One trajectory row; the launcher builds the same rows from the graph's topics.

    ``est_cov`` is the SLAM pose covariance as (xx, xy, xpsi, yy, ypsi, psipsi); ``velocity``
    may carry the goal status third (``Velocity.goal_status``; 0 when absent).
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
    row['goal_status'] = float(velocity[2]) if len(velocity) > 2 else 0.0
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


class StepLog:
    """The complete steps of a run, in stamp order: rows, detection onsets, the end rule.

    ``take(t_ns, values)`` logs one step from the values of its ``MONITOR_INPUTS`` topics and
    returns why the run ends with it ('goal' once the goal was reached the settle time ago,
    'goal reached, uncertain (95 % radius X m)' for an uncertain claim, 'no progress for N s'
    when ``goal`` is given and the rover has not progressed for ``no_progress_s``
    (``rover_common.run_end.ProgressClock``: no closer to the goal, or only old ground),
    'duration' at the last step; ``RunEnd``), else None.
    Steps after the end are not logged.

    Each row goes to every callable of ``sinks`` (a streaming summary, a CSV writer), and is
    kept in :attr:`rows` only with ``keep_rows`` (the default); without it the log holds no
    row (:attr:`steps` counts them), so a long run's memory does not grow with its steps.
    """

    def __init__(self, duration_s: float, dt_s: float, *,
                 goal: tuple[float, float] | None = None, no_progress_s: float = 0.0,
                 keep_rows: bool = True,
                 sinks: Sequence[Callable[[dict[str, float]], None]] = ()) -> None:
        self.end = RunEnd(duration_s, dt_s, no_progress_s=no_progress_s)
        self.goal = goal
        self.keep_rows = keep_rows
        self.sinks = tuple(sinks)
        self.rows: list[dict[str, float]] = []  # the rows logged (only with keep_rows)
        self.steps = 0  # the steps logged
        self.detections = 0  # onsets of the observer's detection flag
        self.final_landmarks: list[tuple[float, float]] = []  # the map of the last step
        self._was_detected = False

    @property
    def reason(self) -> str | None:
        """Why the run ended (``RunEnd.reason``: goal, uncertain, no progress, duration)."""
        return self.end.reason

    @property
    def goal_time_s(self) -> float | None:
        """When the goal was first reached [s] (None before)."""
        return self.end.goal_time_s

    def take(self, t_ns: int, values: Mapping[str, Any]) -> str | None:
        """Log step ``t_ns``; the reason the run ends with it, or None."""
        if self.end.reason is not None:
            return self.end.reason
        landmarks = values['slam_landmarks']
        row = row_from_values(
            t_ns, truth=values['ground_truth'], twist=values['ground_truth_twist'],
            pose=values['slam_pose'], disturbance=values['disturbance'],
            rough=values['rough_terrain'], setpoint=values['setpoint'],
            velocity=values['velocity'], thrust=values['thrust'], landmarks=len(landmarks))
        self.steps += 1
        if self.keep_rows:
            self.rows.append(row)
        for sink in self.sinks:
            sink(row)
        self.final_landmarks = list(landmarks)
        detected = values['rough_terrain'].detected
        if detected and not self._was_detected:
            self.detections += 1
        self._was_detected = detected
        velocity, pose = values['velocity'], values['slam_pose']
        distance = None
        if self.goal is not None:
            distance = math.hypot(pose.pose.x_m - self.goal[0], pose.pose.y_m - self.goal[1])
        c = pose.cov
        return self.end.update(t_ns, velocity.hold, distance,
                               position=(pose.pose.x_m, pose.pose.y_m),
                               goal_status=velocity.goal_status,
                               radius95_m=radius95_m(c[0], c[1], c[3]))


class StepAssembler:
    """A passive observer's steps: stamped values grouped by exact stamp, in stamp order.

    ``offer(key, t_ns, value)`` and ``clock(t_ns)`` return the steps they complete, in stamp
    order (step k is t_k = k ``step_ns``); ``poll(now_s)`` gives up the next step once it is
    known lost for ``grace_s`` (see the module docstring) and returns the steps completed
    after it. A value stamped ahead of the clock is not yet its step's: it is kept only until
    one comes in its step's time (a future-stamped fake must not replace the real one), and a
    step holding one is final once the clock has moved past it. Given-up stamps are kept in
    ``lost``. Pure and not thread-safe: the caller serialises the calls.
    """

    def __init__(self, keys: Sequence[str], step_ns: int,
                 grace_s: float = LOST_STEP_GRACE_S) -> None:
        self.keys = tuple(keys)
        self.step_ns = step_ns
        self.grace_s = grace_s
        self.next_ns = 0  # the stamp of the next step to take
        self.clock_ns: int | None = None
        self.lost: list[int] = []  # stamps of the steps given up
        self._pending: dict[int, dict[str, Any]] = {}
        self._early: dict[int, set[str]] = {}
        self._doomed: tuple[int, float] | None = None  # (stamp, since) known lost

    def missing(self) -> list[str]:
        """Return the keys the next step still waits for."""
        group = self._pending.get(self.next_ns, {})
        return [k for k in self.keys if k not in group]

    def offer(self, key: str, t_ns: int, value: Any) -> list[Step]:
        """Take one value of topic ``key`` stamped ``t_ns``; the steps it completes."""
        if t_ns < self.next_ns:
            return []  # a step already taken or given up (duplicate or replayed history)
        group = self._pending.setdefault(t_ns, {})
        early = self._early.setdefault(t_ns, set())
        if key in group and key not in early:
            return []  # keep the first value that came in its step's time
        group[key] = value
        if self.clock_ns is not None and t_ns > self.clock_ns:
            early.add(key)
        else:
            early.discard(key)
        return self._advance()

    def clock(self, t_ns: int) -> list[Step]:
        """Take a clock tick (the newest counts); the steps it completes."""
        self.clock_ns = t_ns if self.clock_ns is None else max(self.clock_ns, t_ns)
        return self._advance()

    def poll(self, now_s: float) -> list[Step]:
        """Give up the next step if it has been known lost for ``grace_s``; the steps after it.

        ``now_s`` is a steady clock's time [s]. Call it periodically: a lost step is noticed
        here only.
        """
        if not self._later_complete():
            self._doomed = None
            return []
        if self._doomed is None or self._doomed[0] != self.next_ns:
            self._doomed = (self.next_ns, now_s)
        if now_s - self._doomed[1] < self.grace_s:
            return []
        self.lost.append(self.next_ns)
        self._pending.pop(self.next_ns, None)
        self._early.pop(self.next_ns, None)
        self.next_ns += self.step_ns
        self._doomed = None
        return self._advance()

    def _complete(self, t_ns: int) -> bool:
        if len(self._pending.get(t_ns, ())) != len(self.keys):
            return False
        # a value that came early is final once the clock has moved past its step
        return not self._early.get(t_ns) or (self.clock_ns is not None and self.clock_ns > t_ns)

    def _later_complete(self) -> bool:
        return any(t > self.next_ns and self._complete(t) for t in self._pending)

    def _advance(self) -> list[Step]:
        done: list[Step] = []
        while self._complete(self.next_ns):
            done.append((self.next_ns, self._pending.pop(self.next_ns)))
            self._early.pop(self.next_ns, None)
            self.next_ns += self.step_ns
        return done
