"""DAC observer node (eqs. 29-31) and rough-terrain detector.

Subscribes  /rover/odometry        geometry_msgs/TwistStamped  (base_link) measured V, omega
            /control/thrust        geometry_msgs/WrenchStamped (base_link) applied U_c, -M_c
Publishes   /observer/disturbance  geometry_msgs/AccelStamped  (base_link)
                linear.x = z_t1_hat [m/s^2], angular.z = z_r1_hat [rad/s^2]
            /observer/rough_terrain geometry_msgs/Vector3Stamped (base_link)
                x = 1.0 if rough terrain is detected else 0.0, y = |z_t1_hat| [m/s^2],
                z = detection threshold [m/s^2]
Both are stamped with the odometry stamp t_k.
"""
from __future__ import annotations

from typing import Any, Mapping

from geometry_msgs.msg import AccelStamped, TwistStamped, Vector3Stamped, WrenchStamped

from rover_common import codec
from rover_common.ros import (BASE_FRAME, STEP_QOS, STEP_SUB_QOS, BadMessage, RoverNode,
                              finite_values, header_ns, run_node)
from rover_common.messages import Odometry, Thrust
from rover_observer.settings import OBSERVER_SPECS, build_observer
from rover_observer.stepper import ObserverOutput, ObserverSequencer, ObserverStepper

MAX_SPEED = 100.0
MAX_THRUST = 100.0


class ObserverNode(RoverNode):
    SPECS = OBSERVER_SPECS
    LIVE = frozenset({'threshold_on_mps2', 'threshold_off_mps2', 'samples_on', 'samples_off'})

    def __init__(self, **kwargs: Any) -> None:
        super().__init__('dac_observer', **kwargs)
        self.sequencer = ObserverSequencer(ObserverStepper(self.values))
        self.pub_z = self.create_publisher(AccelStamped, 'observer/disturbance', STEP_QOS)
        self.pub_det = self.create_publisher(Vector3Stamped, 'observer/rough_terrain', STEP_QOS)
        self.create_subscription(TwistStamped, 'rover/odometry',
                                 self.guarded('/rover/odometry', self.on_odometry), STEP_SUB_QOS)
        self.create_subscription(WrenchStamped, 'control/thrust',
                                 self.guarded('/control/thrust', self.on_thrust), STEP_SUB_QOS)
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        build_observer(values)

    def apply_live(self, values: Mapping[str, Any]) -> None:
        self.sequencer.stepper.reconfigure(values)

    def on_odometry(self, msg: TwistStamped) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='odometry')
        v, w = msg.twist.linear.x, msg.twist.angular.z
        finite_values('odometry', (v, w), limit=MAX_SPEED)
        try:
            self.publish(self.sequencer.add_odometry(t_ns, Odometry(v, w)))
        except ValueError as exc:
            raise BadMessage(str(exc)) from exc

    def on_thrust(self, msg: WrenchStamped) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='thrust')
        u_c, m_c = codec.wrench_to_thrust(msg.wrench.force.x, msg.wrench.torque.z)
        finite_values('thrust', (u_c, m_c), limit=MAX_THRUST)
        try:
            self.publish(self.sequencer.add_thrust(t_ns, Thrust(u_c, m_c)))
        except ValueError as exc:
            raise BadMessage(str(exc)) from exc

    def publish(self, outputs: list[tuple[int, ObserverOutput]]) -> None:
        for t_ns, o in outputs:
            sec, nsec = codec.ns_to_stamp(t_ns)
            z = AccelStamped()
            z.header.stamp.sec, z.header.stamp.nanosec, z.header.frame_id = sec, nsec, BASE_FRAME
            z.accel.linear.x, z.accel.angular.z = o.z_t1_hat, o.z_r1_hat
            d = Vector3Stamped()
            d.header = z.header
            d.vector.x = 1.0 if o.detected else 0.0
            d.vector.y = abs(o.z_t1_hat)
            d.vector.z = self.values['threshold_on_mps2']
            self.pub_z.publish(z)
            self.pub_det.publish(d)


def main(args: list[str] | None = None) -> int:
    return run_node(ObserverNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
