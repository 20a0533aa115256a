"""One step of the simulator and of the range/bearing sensor (pure: no rclpy).

The nodes and the headless runner drive these, so a step is defined once. Values in and out
are the topic value types of ``rover_common.messages``; stamps are integer ns (t_k = k dT).
"""
from __future__ import annotations

from typing import Any, Mapping, NamedTuple

from rover_common.codec import step_time_ns
from rover_common.messages import Odometry, Pose2D, Thrust, TruthTwist
from rover_common.run_end import last_step
from rover_sim.dynamics import RoverState, measure_odometry, thrusts_from_force_moment
from rover_sim.sensor import in_dropout
from rover_sim.settings import (ODOMETRY_STREAM, SENSOR_STREAM, apply_scenario, build_sensor,
                                build_sim, rng_stream)

MAX_STAMP_JUMP_NS = 60 * 1_000_000_000  # a pose stamp this far past the last one is absurd

Detections = tuple[tuple[float, float], ...]  # (range_m, bearing_rad) per visible landmark


class SimOutputs(NamedTuple):
    """What the simulator publishes for step k (stamp ``t_ns``)."""

    t_ns: int
    truth: Pose2D
    truth_twist: TruthTwist
    odometry: Odometry


class SimulatorStepper:
    """The simulated rover: eqs. (1)-(6), (44)-(45), step by step.

    ``values`` are resolved simulator values with the scenario applied
    (:func:`build_sim_stepper` applies it). Step k: :meth:`outputs` (the true
    state and the track odometry measured at t_k; the odometry noise is drawn once per step),
    then :meth:`advance` with the command for [t_k, t_k+1].
    """

    def __init__(self, values: Mapping[str, Any]) -> None:
        self.core = build_sim(values)
        self.dt_s: float = self.core.dt_s
        self.duration_s: float = values['duration_s']
        self.no_progress_s: float = values['no_progress_s']  # for RunEnd (not used here)
        self.seed: int = values['seed']
        self.last_k = last_step(self.duration_s, self.dt_s)
        self.k = 0
        self.state: RoverState = self.core.start
        self._rng = rng_stream(values['seed'], ODOMETRY_STREAM)
        self._outputs: SimOutputs | None = None

    @property
    def t_ns(self) -> int:
        """The stamp of step k [ns]."""
        return step_time_ns(self.k, self.dt_s)

    @property
    def half_gauge_b_m(self) -> float:
        """Half track gauge b [m] (converts (U_c, M_c) to track thrusts)."""
        return self.core.dynamics.rover.half_gauge_b_m

    def outputs(self) -> SimOutputs:
        """Step k's truth and odometry (the same object if asked again within step k)."""
        if self._outputs is None or self._outputs.t_ns != self.t_ns:
            s = self.state
            odo = measure_odometry(s, self.core.odometry_noise, self._rng)
            self._outputs = SimOutputs(self.t_ns, Pose2D(s.x_m, s.y_m, s.psi_rad),
                                       TruthTwist(s.v_mps, s.omega_radps),
                                       Odometry(odo.speed_mps, odo.yaw_rate_radps))
        return self._outputs

    def advance(self, thrust: Thrust) -> bool:
        """Integrate [t_k, t_k+1] holding ``thrust`` (eqs. 13, 19 inverted); k becomes k+1.

        Returns False when the new step is past the duration (``run_end.last_step``): it is
        not published and the run is over.
        """
        inputs = thrusts_from_force_moment(u_c_n=thrust.u_c_n, m_c_nm=thrust.m_c_nm,
                                           half_gauge_b_m=self.half_gauge_b_m)
        self.state = self.core.dynamics.step(self.state, inputs, self.dt_s)
        self.k += 1
        return self.k <= self.last_k

    def reconfigure(self, values: Mapping[str, Any]) -> None:
        """Live changes: none affects the stepping (``command_timeout_s`` is the node's)."""


class SensorStepper:
    """The range/bearing sensor (eqs. 39-40) per true pose, with the scenario's dropouts.

    ``values`` are resolved sensor values with the scenario applied (its
    ``landmark_dropouts`` included). Poses must come in stamp order; a stale, repeated or
    absurdly far stamp raises ValueError and changes nothing (no noise is drawn).
    """

    def __init__(self, values: Mapping[str, Any]) -> None:
        self.sensor = build_sensor(values)
        self.dropouts: tuple[tuple[float, float], ...] = tuple(
            (float(a), float(b)) for a, b in values.get('landmark_dropouts', ()))
        self._rng = rng_stream(values['seed'], SENSOR_STREAM)
        self.last_ns: int | None = None

    def step(self, t_ns: int, truth: Pose2D) -> Detections:
        """Detect from the true pose of step ``t_ns``: ``((range_m, bearing_rad), ...)``.

        Empty inside a dropout window [t_start_s, t_end_s) or when nothing is in view.
        """
        if self.last_ns is not None and t_ns <= self.last_ns:
            raise ValueError(f'ground truth stamp {t_ns} ns is not newer than '
                             f'{self.last_ns} ns')
        if self.last_ns is not None and t_ns > self.last_ns + MAX_STAMP_JUMP_NS:
            raise ValueError(f'ground truth stamp jumps {(t_ns - self.last_ns) * 1e-9:.1f} s '
                             f'ahead (more than {MAX_STAMP_JUMP_NS * 1e-9:.0f} s): absurd')
        if in_dropout(t_ns * 1e-9, self.dropouts):
            out: Detections = ()
        else:
            dets = self.sensor.observe(truth.x_m, truth.y_m, truth.psi_rad, self._rng)
            out = tuple((d.range_m, d.bearing_rad) for d in dets)
        self.last_ns = t_ns
        return out

    def reconfigure(self, values: Mapping[str, Any]) -> None:
        """Live changes: the sensor has no live parameters."""


def build_sim_stepper(values: Mapping[str, Any]) -> SimulatorStepper:
    """Build the graph entry's SimulatorStepper from resolved values (scenario applied here)."""
    return SimulatorStepper(apply_scenario(values)[0])


def build_sensor_stepper(values: Mapping[str, Any]) -> SensorStepper:
    """Build the graph entry's SensorStepper from resolved values (scenario applied here)."""
    return SensorStepper(apply_scenario(values)[0])
