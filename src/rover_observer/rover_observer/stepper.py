"""Per-step use of the observer cores, shared by the node and the headless runner (no rclpy)."""
from __future__ import annotations

from typing import NamedTuple

from rover_observer.settings import ObserverCore


class ObserverOutput(NamedTuple):
    z_t1_hat: float      # [m/s^2]
    z_r1_hat: float      # [rad/s^2]
    speed_hat: float     # [m/s]
    yaw_rate_hat: float  # [rad/s]
    detected: bool


class ObserverStepper:
    """Step k: advance both observers with step k-1's measurement and command, then detect."""

    def __init__(self, core: ObserverCore) -> None:
        self.core = core

    def step(self, previous: tuple[float, float, float, float] | None) -> ObserverOutput:
        """``previous`` = (speed_mps, yaw_rate_radps, U_c, M_c) of step k-1, None at k = 0."""
        if previous is not None:
            speed, yaw_rate, u_c, m_c = previous
            self.core.translational.step(u=u_c, y=speed)
            self.core.rotational.step(u=m_c, y=yaw_rate)
        t = self.core.translational.estimate
        r = self.core.rotational.estimate
        detected = self.core.detector.update(t.z1)
        return ObserverOutput(t.z1, r.z1, t.rate, r.rate, detected)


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
        self.odometry: dict[int, tuple[float, float]] = {}
        self.thrust: dict[int, tuple[float, float]] = {}
        self.last_ns: int | None = None
        self.last_thrust: tuple[float, float] = (0.0, 0.0)
        self.late_steps = 0

    def add_odometry(self, t_ns: int, speed: float, yaw_rate: float) -> list[tuple[int, ObserverOutput]]:
        if (self.last_ns is not None and t_ns <= self.last_ns) or t_ns in self.odometry:
            raise ValueError(f'odometry stamp {t_ns} ns is stale or duplicate')
        newest = max([self.last_ns or 0, *self.odometry])
        if (self.last_ns is not None or self.odometry) and t_ns > newest + MAX_STAMP_JUMP_NS:
            raise ValueError(f'odometry stamp jumps {(t_ns - newest) * 1e-9:.1f} s ahead: absurd')
        self.odometry[t_ns] = (speed, yaw_rate)
        return self._drain()

    def add_thrust(self, t_ns: int, u_c: float, m_c: float) -> list[tuple[int, ObserverOutput]]:
        if (self.last_ns is not None and t_ns < self.last_ns) or t_ns in self.thrust:
            raise ValueError(f'thrust stamp {t_ns} ns is stale or duplicate')
        if self.last_ns is not None and t_ns > self.last_ns + MAX_STAMP_JUMP_NS:
            raise ValueError(f'thrust stamp jumps {(t_ns - self.last_ns) * 1e-9:.1f} s ahead: absurd')
        self.thrust[t_ns] = (u_c, m_c)
        return self._drain()

    def _drain(self) -> list[tuple[int, ObserverOutput]]:
        out = []
        while True:
            newer = sorted(s for s in self.odometry if self.last_ns is None or s > self.last_ns)
            if not newer:
                break
            nxt = newer[0]
            if self.last_ns is None:
                previous = None
            else:
                speed, yaw_rate = self.odometry[self.last_ns]
                if self.last_ns in self.thrust:
                    self.last_thrust = self.thrust[self.last_ns]
                elif len(newer) >= 2:
                    self.late_steps += 1  # hold the last thrust seen
                else:
                    break
                previous = (speed, yaw_rate, *self.last_thrust)
            out.append((nxt, self.stepper.step(previous)))
            if self.last_ns is not None:
                self.odometry.pop(self.last_ns, None)
            for s in [s for s in self.thrust if s <= (self.last_ns if self.last_ns is not None else -1)]:
                del self.thrust[s]
            self.last_ns = nxt
        return out
