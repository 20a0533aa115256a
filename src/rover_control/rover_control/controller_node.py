"""DI controller node (eqs. 13, 19) with LQR gains and observer feed-forward.

Graph node ``di_controller``:

Subscribes  /slam/pose            PoseWithCovarianceStamped (map)
            /guidance/setpoint    PoseStamped (map): x_c, y_c, psi_c
            /guidance/velocity    TwistStamped (map): zero = goal reached -> hold
            /observer/disturbance AccelStamped (base_link): z_t1_hat, z_r1_hat
            /rover/odometry       TwistStamped (base_link): error rates
Publishes   /control/thrust       WrenchStamped (base_link):
                                  force.x = U_c = F1 + F2 [N], torque.z = -M_c = b (F2 - F1)
                                  [N m]

All five inputs are matched by exact stamp t_k;
:class:`rover_control.stepper.ControllerStepper` steps; the command carries t_k. Values are
decoded and encoded with ``rover_common.messages.CODECS`` (the torque sign lives there).

Safety watchdog (real time; parameter ``watchdog_periods`` N, 0 = off, the launcher sets it
in real-time mode): when no complete input set has arrived for N control periods of wall
time, the node warns once and commands zero thrust, stamped with the current /clock step,
once per step; it resumes as soon as fresh inputs complete a step. (Holding a moving
command is what the simulator would do otherwise.) The zero command never takes the place
of a step's own command: when the inputs of a step come late (a paused node catching up),
its command is still computed and published, so every step's command reaches its readers
(the simulator drops the ones for steps it has passed; the monitor completes the step).
"""
from __future__ import annotations

import dataclasses
import time
from typing import Any, Mapping

from rclpy.clock import Clock as RosClock, ClockType

from rover_common.messages import CODECS, Thrust
from rover_common.ros import RoverNode, run_node
from rover_control.stepper import build_controller_stepper

ZERO_THRUST = Thrust(0.0, 0.0)


class ControllerNode(RoverNode):
    """Decode, sync by stamp, step the controller, encode; plus the real-time watchdog."""

    NODE = 'di_controller'
    LIVE = frozenset({'lqr_q', 'lqr_r', 'max_track_thrust_n', 'watchdog_periods'})

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.stepper = build_controller_stepper(self.values)
        self.advertise_outputs()
        self.match_inputs()
        self.last_fresh: float | None = None  # wall time of the last complete input set
        self.last_command_ns: int | None = None
        self.watchdog_tripped = False
        self.watchdog_commands = 0
        self.create_timer(self.values['dt_s'] / 3.0, self.on_watchdog,
                          clock=RosClock(clock_type=ClockType.STEADY_TIME))
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        """Build a candidate stepper (raises on invalid values)."""
        build_controller_stepper(values)

    def apply_live(self, values: Mapping[str, Any]) -> None:
        """Rebuild the controller with the accepted gains and limit."""
        self.stepper.reconfigure(values)

    def on_watchdog(self) -> None:
        """Zero thrust once per /clock step while the inputs are older than N periods."""
        n = self.values['watchdog_periods']
        if n <= 0 or self.last_fresh is None or self.clock_ns is None or self.stopped:
            return
        age = time.monotonic() - self.last_fresh
        if age <= n * self.values['dt_s']:
            return
        if not self.watchdog_tripped:
            self.watchdog_tripped = True
            self.get_logger().warning(
                f'watchdog: inputs are {age:.2f} s old (more than {n} periods); '
                f'commanding zero thrust')
        if self.last_command_ns is None or self.clock_ns > self.last_command_ns:
            self.watchdog_commands += 1
            self.send(self.clock_ns, ZERO_THRUST)

    def send(self, t_ns: int, thrust: Thrust) -> None:
        """Publish the command of step ``t_ns``."""
        if self.last_command_ns is None or t_ns > self.last_command_ns:
            self.last_command_ns = t_ns
        self.publish('thrust', CODECS['thrust'].encode(t_ns, thrust))

    def step(self, t_ns: int, group: Mapping[str, Any]) -> None:
        """Step k with its matched inputs; publish its command (also after the watchdog's)."""
        if self.stopped:
            return
        thrust = self.stepper.step(t_ns, group['slam_pose'].pose, group['setpoint'],
                                   group['velocity'], group['disturbance'], group['odometry'])
        self.last_fresh = time.monotonic()
        if self.watchdog_tripped:
            self.watchdog_tripped = False
            self.get_logger().info('watchdog: fresh inputs again; resuming control')
        self.send(t_ns, thrust)

    def stats(self) -> dict[str, Any]:
        """Counters, with the synchroniser's and the watchdog's."""
        return {**super().stats(), 'sync': dataclasses.asdict(self.sync.stats),
                'watchdog_commands': self.watchdog_commands,
                'watchdog_tripped': self.watchdog_tripped}


def main(args: list[str] | None = None) -> int:
    """Run the node (``ros2 run rover_control di_controller``)."""
    return run_node(ControllerNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
