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
