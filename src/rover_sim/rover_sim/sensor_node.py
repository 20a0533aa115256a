"""Range/bearing sensor node (eqs. 39-40): sees the world only through the true pose and map.

Subscribes  /rover/ground_truth        geometry_msgs/PoseStamped (map)
Publishes   /rover/landmark_detections geometry_msgs/PoseArray   (base_link), one point per
            detection at (r cos(phi), r sin(phi)); orientation identity. Same stamp as the
            pose. An empty array means "nothing in view" and is published too (the SLAM
            waits for it); inside a scenario's landmark_dropouts window every array is empty.

Thin node: the step is ``rover_sim.stepper.SensorStepper``; the values cross the wire with
``rover_common.messages.CODECS``.
"""
from __future__ import annotations

from typing import Any, Mapping

from rover_common.messages import CODECS, Pose2D
from rover_common.ros import RoverNode, run_node
from rover_sim.stepper import build_sensor_stepper


class SensorNode(RoverNode):
    """The range/bearing sensor behind the graph's topics."""

    NODE = 'range_bearing_sensor'

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.stepper = build_sensor_stepper(self.values)
        self._encode = CODECS['landmark_detections'].encode
        self.advertise_outputs()
        self.subscribe('ground_truth', self.on_pose)
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        """Build a candidate sensor (raises on invalid values)."""
        build_sensor_stepper(values)

    def on_pose(self, stamp_ns: int, truth: Pose2D) -> None:
        """Step ``stamp_ns``: publish the detections from the true pose."""
        if self.stopped:
            return
        detections = self.stepper.step(stamp_ns, truth)
        self.publish('landmark_detections', self._encode(stamp_ns, detections))


def main(args: list[str] | None = None) -> int:
    """Run the sensor node (``ros2 run rover_sim range_bearing_sensor``)."""
    return run_node(SensorNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
