"""EKF-SLAM node (eqs. 37-43), unknown data association.

Subscribes  /rover/odometry            geometry_msgs/TwistStamped (base_link) V, omega
            /rover/landmark_detections geometry_msgs/PoseArray   (base_link) points (r cos phi, r sin phi)
Publishes   /slam/pose                 geometry_msgs/PoseWithCovarianceStamped (map)
            /slam/landmarks            geometry_msgs/PoseArray (map) confirmed landmark positions
Step k (both inputs stamped t_k, matched exactly): predict over [t_k-1, t_k] with step k-1's
(and, midpoint discretisation, step k's) odometry, update with z(k), publish with stamp t_k.
"""
from __future__ import annotations

import math
from typing import Any, Mapping

from geometry_msgs.msg import Pose, PoseArray, PoseWithCovarianceStamped, TwistStamped

from rover_common import codec
from rover_common.ros import (BASE_FRAME, MAP_FRAME, STEP_QOS, STEP_SUB_QOS, BadMessage, RoverNode,
                              finite_values, header_ns, run_node)
from rover_common.sync import ExactTimeSynchronizer
from rover_slam.settings import SLAM_SPECS, apply_scenario, build_slam
from rover_slam.stepper import slam_step

MAX_RANGE_M = 1000.0
MAX_SPEED = 100.0


class SlamNode(RoverNode):
    SPECS = SLAM_SPECS

    def __init__(self, **kwargs: Any) -> None:
        super().__init__('ekf_slam', **kwargs)
        self.slam = build_slam(apply_scenario(self.values))
        self.sync: ExactTimeSynchronizer[Any] = ExactTimeSynchronizer(('odometry', 'detections'))
        self.prev: tuple[int, tuple[float, float]] | None = None
        self.pub_pose = self.create_publisher(PoseWithCovarianceStamped, 'slam/pose', STEP_QOS)
        self.pub_map = self.create_publisher(PoseArray, 'slam/landmarks', STEP_QOS)
        self.create_subscription(TwistStamped, 'rover/odometry',
                                 self.guarded('/rover/odometry', self.on_odometry), STEP_SUB_QOS)
        self.create_subscription(PoseArray, 'rover/landmark_detections',
                                 self.guarded('/rover/landmark_detections', self.on_detections),
                                 STEP_SUB_QOS)
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        build_slam(apply_scenario(values))

    def on_odometry(self, msg: TwistStamped) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='odometry')
        v, w = msg.twist.linear.x, msg.twist.angular.z
        finite_values('odometry', (v, w), limit=MAX_SPEED)
        self.offer('odometry', t_ns, (v, w))

    def on_detections(self, msg: PoseArray) -> None:
        t_ns = header_ns(msg, frame_id=BASE_FRAME, label='detections')
        obs = []
        for p in msg.poses:
            finite_values('detection', (p.position.x, p.position.y), limit=MAX_RANGE_M)
            r, b = codec.point_to_range_bearing(p.position.x, p.position.y)
            if r <= 0.0:
                raise BadMessage('detection at zero range')
            obs.append((r, b))
        self.offer('detections', t_ns, obs)

    def offer(self, topic: str, t_ns: int, value: Any) -> None:
        status, groups = self.sync.add(topic, t_ns, value)
        if status != 'ok':
            raise BadMessage(f'{topic} stamp {t_ns * 1e-9:.3f} s is {status}')
        for stamp, group in groups:
            self.step(stamp, group['odometry'], group['detections'])

    def step(self, t_ns: int, odom: tuple[float, float], obs: list[tuple[float, float]]) -> None:
        prev_odom, dt = None, 0.0
        if self.prev is not None:
            prev_odom, dt = self.prev[1], (t_ns - self.prev[0]) / 1e9
        slam_step(self.slam, previous_odometry=prev_odom, dt_s=dt if prev_odom else 1.0,
                  observations=obs, odometry=odom)
        self.prev = (t_ns, odom)
        x = self.slam.pose
        cov = self.slam.pose_cov
        sec, nsec = codec.ns_to_stamp(t_ns)
        pose = PoseWithCovarianceStamped()
        pose.header.stamp.sec, pose.header.stamp.nanosec, pose.header.frame_id = sec, nsec, MAP_FRAME
        pose.pose.pose.position.x, pose.pose.pose.position.y = float(x[0]), float(x[1])
        o = pose.pose.pose.orientation
        o.x, o.y, o.z, o.w = codec.yaw_to_quaternion(float(x[2]))
        c = [0.0] * 36  # row-major (x, y, z, rot_x, rot_y, rot_z)
        idx = {0: 0, 1: 1, 2: 5}
        for i, a in idx.items():
            for j, b in idx.items():
                c[a * 6 + b] = float(cov[i, j])
        pose.pose.covariance = c
        lm = PoseArray()
        lm.header = pose.header
        for lx, ly in self.slam.landmarks:
            p = Pose()
            p.position.x, p.position.y = float(lx), float(ly)
            p.orientation.w = 1.0
            lm.poses.append(p)
        if not all(math.isfinite(v) for v in c):
            self.warn_limited('nonfinite', 'SLAM covariance became non-finite; not publishing')
            return
        self.pub_pose.publish(pose)
        self.pub_map.publish(lm)


def main(args: list[str] | None = None) -> int:
    return run_node(SlamNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
