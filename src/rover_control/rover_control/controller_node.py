"""DI controller node (eqs. 13, 19) with LQR gains and observer feed-forward.

Subscribes  /slam/pose            geometry_msgs/PoseWithCovarianceStamped (map)
            /guidance/setpoint    geometry_msgs/PoseStamped (map): x_c, y_c, psi_c
            /guidance/velocity    geometry_msgs/TwistStamped (map): zero = goal reached -> hold
            /observer/disturbance geometry_msgs/AccelStamped (base_link): z_t1_hat, z_r1_hat
            /rover/odometry       geometry_msgs/TwistStamped (base_link): error rates
Publishes   /control/thrust       geometry_msgs/WrenchStamped (base_link):
                                  force.x = U_c = F1 + F2 [N], torque.z = -M_c = b (F2 - F1) [N m]
All five inputs are matched by exact stamp t_k; the command carries t_k.

Safety watchdog (real time; parameter ``watchdog_periods`` N, 0 = off, the launcher sets it
in real-time mode): when no complete input set has arrived for N control periods of wall
time, the node warns once and commands zero thrust, stamped with the current /clock step,
once per step; it resumes as soon as fresh inputs complete a step. (Holding a moving
command is what the simulator would do otherwise.)
"""
from __future__ import annotations

import time
from typing import Any, Mapping

from rclpy.clock import Clock as RosClock, ClockType
from geometry_msgs.msg import AccelStamped, PoseStamped, PoseWithCovarianceStamped, TwistStamped, WrenchStamped

from rover_common import codec
from rover_common.ros import (BASE_FRAME, MAP_FRAME, STEP_QOS, BadMessage, RoverNode, finite_values,
                              header_ns, planar_pose, run_node)
from rover_common.sync import ExactTimeSynchronizer
from rover_control.settings import CONTROLLER_SPECS, build_controller

TOPICS = ('pose', 'setpoint', 'velocity', 'disturbance', 'odometry')


class ControllerNode(RoverNode):
    SPECS = CONTROLLER_SPECS
    LIVE = frozenset({'lqr_q', 'lqr_r', 'max_track_thrust_n'})

    def __init__(self, **kwargs: Any) -> None:
        super().__init__('di_controller', **kwargs)
        self.controller = build_controller(self.values)
        self.sync: ExactTimeSynchronizer[Any] = ExactTimeSynchronizer(TOPICS)
        self.pub = self.create_publisher(WrenchStamped, '/control/thrust', STEP_QOS)
        for topic, typ, cb in (('/slam/pose', PoseWithCovarianceStamped, self.on_pose),
                               ('/guidance/setpoint', PoseStamped, self.on_setpoint),
                               ('/guidance/velocity', TwistStamped, self.on_velocity),
                               ('/observer/disturbance', AccelStamped, self.on_disturbance),
                               ('/rover/odometry', TwistStamped, self.on_odometry)):
            self.create_subscription(typ, topic, self.guarded(topic, cb), STEP_QOS)
        self.declare_parameter('watchdog_periods', 0)
        self.last_fresh: float | None = None  # wall time of the last complete input set
        self.last_command_ns: int | None = None
        self.watchdog_tripped = False
        self.watchdog_commands = 0
        self.create_timer(self.values['dt_s'] / 3.0, self.on_watchdog,
                          clock=RosClock(clock_type=ClockType.STEADY_TIME))
        self.running = True

    def on_watchdog(self) -> None:
        n = self.get_parameter('watchdog_periods').value
        if n <= 0 or self.last_fresh is None or self.clock_ns is None:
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
            self.send(self.clock_ns, 0.0, 0.0)

    def send(self, stamp: int, u_c: float, m_c: float) -> None:
        out = WrenchStamped()
        sec, nsec = codec.ns_to_stamp(stamp)
        out.header.stamp.sec, out.header.stamp.nanosec, out.header.frame_id = sec, nsec, BASE_FRAME
        out.wrench.force.x, out.wrench.torque.z = codec.thrust_to_wrench(u_c, m_c)
        self.last_command_ns = stamp
        self.pub.publish(out)

    def validate(self, values: Mapping[str, Any]) -> None:
        build_controller(values)

    def apply_live(self, values: Mapping[str, Any]) -> None:
        self.controller = build_controller(values)

    def on_pose(self, msg: PoseWithCovarianceStamped) -> None:
        t_ns = header_ns(msg, frame_id=MAP_FRAME, label='pose')
        self.offer('pose', t_ns, planar_pose(msg.pose.pose, 'pose'))

    def on_setpoint(self, msg: PoseStamped) -> None:
        t_ns = header_ns(msg, frame_id=MAP_FRAME, label='setpoint')
        self.offer('setpoint', t_ns, planar_pose(msg.pose, 'setpoint'))

    def on_velocity(self, msg: TwistStamped) -> None:
        t_ns = header_ns(msg, frame_id=MAP_FRAME, label='velocity')
        finite_values('velocity', (msg.twist.linear.x, msg.twist.linear.y))
        self.offer('velocity', t_ns, (msg.twist.linear.x, msg.twist.linear.y))

    def on_disturbance(self, msg: AccelStamped) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='disturbance')
        finite_values('disturbance', (msg.accel.linear.x, msg.accel.angular.z))
        self.offer('disturbance', t_ns, (msg.accel.linear.x, msg.accel.angular.z))

    def on_odometry(self, msg: TwistStamped) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='odometry')
        finite_values('odometry', (msg.twist.linear.x, msg.twist.angular.z), limit=100.0)
        self.offer('odometry', t_ns, (msg.twist.linear.x, msg.twist.angular.z))

    def offer(self, topic: str, t_ns: int, value: Any) -> None:
        status, groups = self.sync.add(topic, t_ns, value)
        if status != 'ok':
            raise BadMessage(f'{topic} stamp {t_ns * 1e-9:.3f} s is {status}')
        for stamp, g in groups:
            x, y, psi = g['pose']
            x_c, y_c, psi_c = g['setpoint']
            v_x, v_y = g['velocity']
            z_t1, z_r1 = g['disturbance']
            speed, yaw_rate = g['odometry']
            cmd = self.controller.compute(x_m=x, y_m=y, psi_rad=psi, speed_mps=speed,
                                          yaw_rate_radps=yaw_rate, x_c_m=x_c, y_c_m=y_c,
                                          psi_c_rad=psi_c, z_t1_hat=z_t1, z_r1_hat=z_r1,
                                          hold=(v_x == 0.0 and v_y == 0.0))
            finite_values('thrust command', (cmd.u_c_n, cmd.m_c_nm))
            self.last_fresh = time.monotonic()
            if self.watchdog_tripped:
                self.watchdog_tripped = False
                self.get_logger().info('watchdog: fresh inputs again; resuming control')
            if self.last_command_ns is not None and stamp <= self.last_command_ns:
                continue  # the watchdog already commanded this step
            self.send(stamp, cmd.u_c_n, cmd.m_c_nm)


def main(args: list[str] | None = None) -> int:
    return run_node(ControllerNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
