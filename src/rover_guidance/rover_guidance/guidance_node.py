"""Potential-field guidance node (eqs. 21-28) with the moving repulsive potential (32-36).

Subscribes  /slam/pose             geometry_msgs/PoseWithCovarianceStamped (map)
            /slam/landmarks        geometry_msgs/PoseArray (map): obstacles of eq. (22)
            /observer/disturbance  geometry_msgs/AccelStamped (base_link): linear.x = z_t1_hat
            /observer/rough_terrain geometry_msgs/Vector3Stamped (base_link): x = detected
Publishes   /guidance/setpoint     geometry_msgs/PoseStamped (map): x_c, y_c (27-28), yaw psi_c (26)
            /guidance/velocity     geometry_msgs/TwistStamped (map): linear = (v_x, v_y) of (23)-(24);
                                   exactly zero once the goal is reached (the controller then holds)
            /guidance/hazards      geometry_msgs/PoseArray (map): every remembered hazard point [m]
                                   (position x, y; z = 0; identity orientation), one message per
                                   step, empty before the first detection. avoidance_mode
                                   'region': the region points, each the centre of a disc of radius
                                   hazard_inflation_m; 'origin_free': one centre per hazard;
                                   'paper': the moving centre (32)-(33).
All four inputs are matched by exact stamp t_k; outputs carry t_k.
"""
from __future__ import annotations

from typing import Any, Mapping

from geometry_msgs.msg import (AccelStamped, Pose, PoseArray, PoseStamped,
                               PoseWithCovarianceStamped, TwistStamped, Vector3Stamped)

from rover_common import codec
from rover_common.ros import (BASE_FRAME, MAP_FRAME, STEP_QOS, STEP_SUB_QOS, BadMessage, RoverNode,
                              finite_values,
                              header_ns, planar_pose, run_node)
from rover_common.sync import ExactTimeSynchronizer
from rover_guidance.settings import GUIDANCE_SPECS, apply_scenario, build_guidance

TOPICS = ('pose', 'landmarks', 'disturbance', 'rough_terrain')


class GuidanceNode(RoverNode):
    SPECS = GUIDANCE_SPECS
    LIVE = frozenset(s.name for s in GUIDANCE_SPECS) - {'scenario_file', 'goal', 'avoidance_mode', 'dt_s'}

    def __init__(self, **kwargs: Any) -> None:
        super().__init__('potential_guidance', **kwargs)
        self.guidance = build_guidance(apply_scenario(self.values))
        self.sync: ExactTimeSynchronizer[Any] = ExactTimeSynchronizer(TOPICS)
        self.pub_sp = self.create_publisher(PoseStamped, 'guidance/setpoint', STEP_QOS)
        self.pub_v = self.create_publisher(TwistStamped, 'guidance/velocity', STEP_QOS)
        self.pub_h = self.create_publisher(PoseArray, 'guidance/hazards', STEP_QOS)
        for topic, typ, cb in (('/slam/pose', PoseWithCovarianceStamped, self.on_pose),
                               ('/slam/landmarks', PoseArray, self.on_landmarks),
                               ('/observer/disturbance', AccelStamped, self.on_disturbance),
                               ('/observer/rough_terrain', Vector3Stamped, self.on_detection)):
            self.create_subscription(typ, topic[1:], self.guarded(topic, cb), STEP_SUB_QOS)
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        build_guidance(apply_scenario(values))

    def apply_live(self, values: Mapping[str, Any]) -> None:
        # Keep the hazards already in the map; swap only the configuration.
        self.guidance.config = build_guidance(apply_scenario(values)).config

    def on_pose(self, msg: PoseWithCovarianceStamped) -> None:
        t_ns = header_ns(msg, frame_id=MAP_FRAME, label='pose')
        self.offer('pose', t_ns, planar_pose(msg.pose.pose, 'pose'))

    def on_landmarks(self, msg: PoseArray) -> None:
        t_ns = header_ns(msg, frame_id=MAP_FRAME, label='landmarks')
        lms = []
        for pose in msg.poses:
            finite_values('landmark', (pose.position.x, pose.position.y))
            lms.append((pose.position.x, pose.position.y))
        self.offer('landmarks', t_ns, lms)

    def on_disturbance(self, msg: AccelStamped) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='disturbance')
        finite_values('disturbance', (msg.accel.linear.x, msg.accel.angular.z))
        self.offer('disturbance', t_ns, msg.accel.linear.x)

    def on_detection(self, msg: Vector3Stamped) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='rough_terrain')
        finite_values('rough_terrain', (msg.vector.x, msg.vector.y, msg.vector.z))
        if msg.vector.x not in (0.0, 1.0):
            raise BadMessage(f'rough_terrain.x must be 0 or 1, got {msg.vector.x!r}')
        self.offer('rough_terrain', t_ns, msg.vector.x == 1.0)

    def offer(self, topic: str, t_ns: int, value: Any) -> None:
        status, groups = self.sync.add(topic, t_ns, value)
        if status != 'ok':
            raise BadMessage(f'{topic} stamp {t_ns * 1e-9:.3f} s is {status}')
        for stamp, g in groups:
            x, y, psi = g['pose']
            cmd = self.guidance.step(x_m=x, y_m=y, psi_rad=psi, landmarks_xy=g['landmarks'],
                                     z_t1_hat=g['disturbance'], detected=g['rough_terrain'])
            finite_values('guidance output', cmd[:6])
            sec, nsec = codec.ns_to_stamp(stamp)
            sp = PoseStamped()
            sp.header.stamp.sec, sp.header.stamp.nanosec, sp.header.frame_id = sec, nsec, MAP_FRAME
            sp.pose.position.x, sp.pose.position.y = cmd.x_c_m, cmd.y_c_m
            o = sp.pose.orientation
            o.x, o.y, o.z, o.w = codec.yaw_to_quaternion(cmd.psi_c_rad)
            v = TwistStamped()
            v.header = sp.header
            v.twist.linear.x, v.twist.linear.y = cmd.v_x_mps, cmd.v_y_mps
            hz = PoseArray()
            hz.header = sp.header
            for hx, hy in self.guidance.hazard_points():
                pose = Pose()
                pose.position.x, pose.position.y = hx, hy
                hz.poses.append(pose)
            self.pub_sp.publish(sp)
            self.pub_v.publish(v)
            self.pub_h.publish(hz)


def main(args: list[str] | None = None) -> int:
    return run_node(GuidanceNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
