"""One step of the DAC observers and the detector, for the node and the headless runner.

Pure: no rclpy. :class:`ObserverStepper` is the step (eqs. 30-31, then the detector);
:class:`ObserverSequencer` only orders the node's odometry and thrust messages by stamp and
calls it.
"""
from __future__ import annotations

import math
from typing import Any, Mapping, NamedTuple

from rover_common.messages import Disturbance, Odometry, RoughTerrain, Thrust
from rover_observer.settings import (REORDER_WINDOW_STEPS, ObserverCore, build_observer,
                                     detector_config)


class ObserverOutput(NamedTuple):
    """Step k's disturbance estimates (eqs. 29-31) and rough-terrain flag."""

    disturbance: Disturbance
    rough_terrain: RoughTerrain

    @property
    def z_t1_hat(self) -> float:
        """Translational disturbance estimate [m/s^2]."""
        return self.disturbance.z_t1_hat

    @property
    def z_r1_hat(self) -> float:
        """Rotational disturbance estimate [rad/s^2]."""
        return self.disturbance.z_r1_hat

    @property
    def detected(self) -> bool:
        """The detector's flag after this step."""
        return self.rough_terrain.detected


class ObserverStepper:
    """Step k: advance both observers with step k-1's odometry and command, then detect.

    ``values`` are resolved observer values. :meth:`step` remembers the odometry it was
    given, so step k needs only step k's odometry and the command applied over [t_k-1, t_k]
    (None at k = 0). Stamps must increase; a stale stamp raises ValueError and changes
    nothing.
    """

    def __init__(self, values: Mapping[str, Any]) -> None:
        self.core: ObserverCore = build_observer(values)
        self.last_ns: int | None = None
        self.previous_odometry: Odometry | None = None

    def step(self, t_ns: int, odometry: Odometry,
             previous_thrust: Thrust | None) -> ObserverOutput:
        """Step ``t_ns``: eqs. (30)-(31) over [t_k-1, t_k], then the detector."""
        if self.last_ns is not None and t_ns <= self.last_ns:
            raise ValueError(f'odometry stamp {t_ns} ns is not newer than {self.last_ns} ns')
        for v in odometry:
            if not math.isfinite(v):
                raise ValueError(f'odometry {tuple(odometry)!r} must be finite')
        if self.previous_odometry is not None:
            if previous_thrust is None:
                raise ValueError('step k > 0 needs the command applied over [t_k-1, t_k]')
            self._advance(self.previous_odometry, previous_thrust)
        self.previous_odometry = Odometry(*odometry)
        self.last_ns = t_ns
        return self._output()

    def _advance(self, odometry: Odometry, thrust: Thrust) -> None:
        values = (*odometry, *thrust)
        if not all(math.isfinite(v) for v in values):
            raise ValueError(f'observer inputs {values!r} must be finite')
        self.core.translational.step(u=thrust.u_c_n, y=odometry.speed_mps)
        self.core.rotational.step(u=thrust.m_c_nm, y=odometry.yaw_rate_radps)

    def _output(self) -> ObserverOutput:
        t = self.core.translational.estimate
        r = self.core.rotational.estimate
        detected = self.core.detector.update(t.z1)
        threshold = self.core.detector.config.threshold_on_mps2
        return ObserverOutput(Disturbance(t.z1, r.z1), RoughTerrain(detected, abs(t.z1),
                                                                    threshold))

    def reconfigure(self, values: Mapping[str, Any]) -> None:
        """Apply live detector changes (thresholds, dwell counts); its state is kept."""
        self.core.detector.config = detector_config(values)


def build_observer_stepper(values: Mapping[str, Any]) -> ObserverStepper:
    """Build the graph entry's ObserverStepper from resolved values (no scenario)."""
    return ObserverStepper(values)


MAX_STAMP_JUMP_NS = 60 * 1_000_000_000  # a stamp this far past the newest one is absurd


class ObserverSequencer:
    """Orders odometry and thrust messages by stamp for the observer node (no rclpy).

    Step k is computed when odometry(k) is known and so is the pair (odometry(k-1),
    thrust(k-1)) that advances eqs. (30)-(31). The command of step k-1 comes back through the
    whole graph (SLAM, guidance, controller) while the odometry of the next steps may already
    be here: a bag played faster than the graph computes, a loaded machine, a robot driver
    that does not wait for the controller. So thrust(k-1) is waited for while at most
    ``reorder_window_steps`` (W) odometries beyond odometry(k) are waiting -- the reordering
    window between the two topics, in steps. Only when odometry(k+1+W) is here, or a command
    stamped after t_k-1 has come (each topic arrives in order, so thrust(k-1) never will),
    step k uses the last thrust seen (the simulator held it too) and is counted as late; a
    thrust(k-1) that comes after that is stale. W = 0 gives up as soon as odometry(k+1)
    waits. In lockstep the simulator publishes odometry(k+1) only after thrust(k), so the
    window never fills and nothing changes.
    """

    def __init__(self, stepper: ObserverStepper,
                 reorder_window_steps: int = REORDER_WINDOW_STEPS) -> None:
        if isinstance(reorder_window_steps, bool) or not isinstance(reorder_window_steps, int) \
                or reorder_window_steps < 0:
            raise ValueError(f'reorder_window_steps must be an integer >= 0, '
                             f'got {reorder_window_steps!r}')
        self.stepper = stepper
        self.reorder_window_steps = reorder_window_steps
        self.odometry: dict[int, Odometry] = {}
        self.thrust: dict[int, Thrust] = {}
        self.last_ns: int | None = None
        self.newest_thrust_ns: int | None = None
        self.last_thrust = Thrust(0.0, 0.0)
        self.late_steps = 0
        self.max_wait_steps = 0  # the most odometries beyond step k that waited for thrust(k-1)

    def add_odometry(self, t_ns: int, odometry: Odometry) -> list[tuple[int, ObserverOutput]]:
        """Take odometry(t_ns); the steps that became computable, in stamp order."""
        if (self.last_ns is not None and t_ns <= self.last_ns) or t_ns in self.odometry:
            raise ValueError(f'odometry stamp {t_ns} ns is stale or duplicate')
        newest = max([self.last_ns or 0, *self.odometry])
        if (self.last_ns is not None or self.odometry) and t_ns > newest + MAX_STAMP_JUMP_NS:
            raise ValueError(f'odometry stamp jumps {(t_ns - newest) * 1e-9:.1f} s ahead: '
                             'absurd')
        self.odometry[t_ns] = Odometry(*odometry)
        return self._drain()

    def add_thrust(self, t_ns: int, thrust: Thrust) -> list[tuple[int, ObserverOutput]]:
        """Take thrust(t_ns); the steps that became computable, in stamp order."""
        if (self.last_ns is not None and t_ns < self.last_ns) or t_ns in self.thrust:
            raise ValueError(f'thrust stamp {t_ns} ns is stale or duplicate')
        if self.last_ns is not None and t_ns > self.last_ns + MAX_STAMP_JUMP_NS:
            raise ValueError(f'thrust stamp jumps {(t_ns - self.last_ns) * 1e-9:.1f} s ahead: '
                             'absurd')
        self.thrust[t_ns] = Thrust(*thrust)
        self.newest_thrust_ns = max(t_ns, self.newest_thrust_ns or t_ns)
        return self._drain()

    def _drain(self) -> list[tuple[int, ObserverOutput]]:
        out = []
        while True:
            newer = sorted(s for s in self.odometry if self.last_ns is None or s > self.last_ns)
            if not newer:
                break
            nxt = newer[0]
            previous: Thrust | None = None
            if self.last_ns is not None:
                beyond = len(newer) - 1  # odometries after odometry(k) that are here
                if self.last_ns in self.thrust:
                    self.last_thrust = self.thrust[self.last_ns]
                    self.max_wait_steps = max(self.max_wait_steps, beyond)
                elif beyond > self.reorder_window_steps or (
                        self.newest_thrust_ns is not None
                        and self.newest_thrust_ns > self.last_ns):
                    self.late_steps += 1  # hold the last thrust seen
                else:
                    break
                previous = self.last_thrust
            out.append((nxt, self.stepper.step(nxt, self.odometry[nxt], previous)))
            if self.last_ns is not None:
                self.odometry.pop(self.last_ns, None)
                for s in [s for s in self.thrust if s <= self.last_ns]:
                    del self.thrust[s]
            self.last_ns = nxt
        return out
