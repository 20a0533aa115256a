"""One step of the DAC observers and the detector, for the node and the headless runner.

Pure: no rclpy. :class:`ObserverStepper` is the step (eqs. 30-31, then the detector);
:class:`ObserverSequencer` only orders the node's odometry and thrust messages by stamp and
calls it.
"""
from __future__ import annotations

import math
from typing import Any, Mapping, NamedTuple

from rover_common.messages import Disturbance, Odometry, RoughTerrain, Thrust
from rover_observer.settings import ObserverCore, build_observer, detector_config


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
    thrust(k-1)) that advances eqs. (30)-(31). If thrust(k-1) never comes (real-time mode,
    late command) and odometry(k+1) is already waiting, step k uses the last thrust seen
    (the simulator held it too) and the step is counted as late.
    """

    def __init__(self, stepper: ObserverStepper) -> None:
        self.stepper = stepper
        self.odometry: dict[int, Odometry] = {}
        self.thrust: dict[int, Thrust] = {}
        self.last_ns: int | None = None
        self.last_thrust = Thrust(0.0, 0.0)
        self.late_steps = 0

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
                if self.last_ns in self.thrust:
                    self.last_thrust = self.thrust[self.last_ns]
                elif len(newer) >= 2:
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
