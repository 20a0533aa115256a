"""Range/bearing sensor node (eqs. 39-40): sees the world only through the true pose and the map.

Subscribes  /rover/ground_truth        geometry_msgs/PoseStamped (map)
Publishes   /rover/landmark_detections geometry_msgs/PoseArray   (base_link), one point per
            detection at (r cos(phi), r sin(phi)); orientation identity. Same stamp as the pose.
            An empty array means "nothing in view" and is published too (the SLAM waits for it);
            inside a scenario's landmark_dropouts window every array is empty.
"""
from __future__ import annotations

from typing import Any, Mapping

from geometry_msgs.msg import Pose, PoseArray, PoseStamped

from rover_common import codec
from rover_common.ros import (BASE_FRAME, MAP_FRAME, STEP_QOS, BadMessage, RoverNode, header_ns,
                              planar_pose, run_node)
from rover_sim.sensor import in_dropout
from rover_sim.settings import SENSOR_SPECS, SENSOR_STREAM, apply_scenario, build_sensor, rng_stream


MAX_STAMP_JUMP_NS = 60 * 1_000_000_000  # a stamp this far past the last one is absurd


class SensorNode(RoverNode):
    SPECS = SENSOR_SPECS

    def __init__(self, **kwargs: Any) -> None:
        super().__init__('range_bearing_sensor', **kwargs)
        values, scenario = apply_scenario(self.values)
        self.sensor = build_sensor(values)
        self.dropouts = scenario.landmark_dropouts if scenario is not None else ()
        self.rng = rng_stream(values['seed'], SENSOR_STREAM)
        self.last_ns: int | None = None
        self.pub = self.create_publisher(PoseArray, '/rover/landmark_detections', STEP_QOS)
        self.create_subscription(PoseStamped, '/rover/ground_truth',
                                 self.guarded('/rover/ground_truth', self.on_pose), STEP_QOS)
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        build_sensor(apply_scenario(values)[0])

    def on_pose(self, msg: PoseStamped) -> None:
        t_ns = header_ns(msg, frame_id=MAP_FRAME, label='ground truth')
        x, y, psi = planar_pose(msg.pose, 'ground truth')
        if self.last_ns is not None and t_ns <= self.last_ns:
            raise BadMessage(f'ground truth stamp {t_ns} ns is not newer than {self.last_ns} ns')
        if self.last_ns is not None and t_ns > self.last_ns + MAX_STAMP_JUMP_NS:
            raise BadMessage(f'ground truth stamp jumps {(t_ns - self.last_ns) * 1e-9:.1f} s ahead '
                             f'(more than {MAX_STAMP_JUMP_NS * 1e-9:.0f} s): absurd')
        self.last_ns = t_ns
        out = PoseArray()
        out.header.stamp, out.header.frame_id = msg.header.stamp, BASE_FRAME
        dropout = in_dropout(t_ns * 1e-9, self.dropouts)
        dets = [] if dropout else self.sensor.observe(x, y, psi, self.rng)
        for d in dets:
            pose = Pose()
            pose.position.x, pose.position.y = codec.range_bearing_to_point(d.range_m, d.bearing_rad)
            pose.orientation.w = 1.0
            out.poses.append(pose)
        self.pub.publish(out)


def main(args: list[str] | None = None) -> int:
    return run_node(SensorNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
