r"""Marker node: the run as visualization_msgs/MarkerArray scenes (a side output of the graph).

Subscribes  /rover/odometry            geometry_msgs/TwistStamped   \ the SLAM node's inputs
            /rover/landmark_detections geometry_msgs/PoseArray      /  (for the ellipses)
            /slam/pose                 geometry_msgs/PoseWithCovarianceStamped (map)
            /slam/landmarks            geometry_msgs/PoseArray (map)
            /observer/rough_terrain    geometry_msgs/Vector3Stamped (x = 1 when detected)
            ground_truth_topic         geometry_msgs/PoseStamped (map), '' = none (a robot)
            hazards_topic              geometry_msgs/PoseArray (map): hazards from guidance,
                                       when published they replace the detection onsets
Publishes   /viz/map /viz/landmarks /viz/hazards /viz/path  visualization_msgs/MarkerArray
            (see :mod:`rover_bringup.markers`), reliable + transient-local (late joiners such
            as a recorder or a Foxglove client get the last scenes).
Names are relative (shown in the default namespace); every subscription is reliable and
volatile (rover_common.ros.STEP_SUB_QOS), so any reliable publisher is accepted.

Landmark covariances: /slam/landmarks carries positions only, so this node runs its own copy
of the EKF-SLAM core (:mod:`rover_slam.stepper`, the same code and the ``slam.*`` parameters
of the SLAM node) on the same inputs, matched by exact stamp. It draws the ellipses only while
that copy agrees with /slam/pose (within ``slam_check_tolerance_m``); otherwise it warns and
draws the landmarks without ellipses. Nothing here feeds back into the graph: the lockstep
run is unchanged by it.
"""
from __future__ import annotations

import math
from typing import Any, Mapping, Sequence

from geometry_msgs.msg import Point
from rclpy.qos import DurabilityPolicy, HistoryPolicy, QoSProfile, ReliabilityPolicy
from visualization_msgs.msg import Marker as MarkerMsg, MarkerArray

from rover_bringup.markers import VIZ_KEYS, Marker, MarkerConfig, MarkerScene
from rover_common import codec, graph
from rover_common.params import ParamSpec, resolve
from rover_common.messages import Odometry, Pose2D, RoughTerrain, SlamPose
from rover_common.ros import MAP_FRAME, RoverNode, run_node
from rover_common.scenario import load_scenario
from rover_common.sync import ExactTimeSynchronizer
from rover_slam.settings import SLAM_SPECS, apply_scenario as slam_apply_scenario, build_slam
from rover_slam.stepper import SlamStepper

SLAM_PREFIX = 'slam.'
MARKER_SPECS = (
    ParamSpec(
        name='publish_period_s',
        default=1.0,
        description='simulated time between two marker scenes [s]',
    ),
    ParamSpec(
        name='path_spacing_m', default=0.05, description='spacing of the drawn path points [m]'
    ),
    ParamSpec(
        name='ellipse_probability',
        default=0.95,
        description='probability inside a landmark covariance ellipse (chi-square, 2 dof)',
    ),
    ParamSpec(
        name='goal_tolerance_m',
        default=0.3,
        description="'goal reached' ring radius [m] (as guidance)",
    ),
    ParamSpec(
        name='scenario_file',
        default='',
        description='scenario YAML: obstacles, rough regions, start, goal',
    ),
    ParamSpec(
        name='ground_truth_topic',
        default='',
        description="ground-truth pose topic to draw ('' = none, e.g. on a robot)",
    ),
    ParamSpec(
        name='hazards_topic',
        default=graph.topic('hazards').name,
        description='PoseArray of mapped hazards; replaces the detection onsets when published',
    ),
    ParamSpec(
        name='slam_check_tolerance_m',
        default=1e-9,
        description='max |own EKF copy - /slam/pose| for drawing ellipses [m]',
    ),
)
SPECS = MARKER_SPECS + tuple(
    ParamSpec(
        name=SLAM_PREFIX + s.name,
        default=s.default,
        description=f'as ekf_slam: {s.description}',
        source=s.source,
    )
    for s in SLAM_SPECS
)
VIZ_QOS = QoSProfile(
    reliability=ReliabilityPolicy.RELIABLE,
    durability=DurabilityPolicy.TRANSIENT_LOCAL,
    history=HistoryPolicy.KEEP_LAST,
    depth=100,
)  # ours


def slam_values(values: Mapping[str, Any]) -> dict[str, Any]:
    """Return the ``slam.*`` parameters as the SLAM node's own (resolved against SLAM_SPECS)."""
    return resolve(
        SLAM_SPECS,
        {k[len(SLAM_PREFIX) :]: v for k, v in values.items() if k.startswith(SLAM_PREFIX)},
    )


def marker_config(values: Mapping[str, Any]) -> MarkerConfig:
    """Return the marker core's configuration from resolved values."""
    return MarkerConfig(
        publish_period_s=values['publish_period_s'],
        path_spacing_m=values['path_spacing_m'],
        ellipse_probability=values['ellipse_probability'],
        goal_tolerance_m=values['goal_tolerance_m'],
    )


def build_scene(values: Mapping[str, Any]) -> MarkerScene:
    """Return the marker scene (the scenario's map when a scenario file is given)."""
    cfg = marker_config(values)
    if not values['scenario_file']:
        return MarkerScene(cfg)
    sc = load_scenario(values['scenario_file'])
    return MarkerScene(cfg, landmarks_true=sc.landmarks,
                       rough_regions=[(r.x_m, r.y_m, r.radius_m) for r in sc.rough_regions],
                       start=sc.start[:2], goal=sc.goal)


def to_msg(m: Marker, sec: int, nsec: int) -> MarkerMsg:
    """One core marker as a visualization_msgs/Marker in the map frame."""
    out = MarkerMsg()
    out.header.stamp.sec, out.header.stamp.nanosec, out.header.frame_id = sec, nsec, MAP_FRAME
    out.ns, out.id, out.type, out.action = m.ns, m.id, m.type, m.action
    out.pose.position.x, out.pose.position.y, out.pose.position.z = m.x_m, m.y_m, m.z_m
    o = out.pose.orientation
    o.x, o.y, o.z, o.w = codec.yaw_to_quaternion(m.yaw_rad)
    out.scale.x, out.scale.y, out.scale.z = m.scale
    out.color.r, out.color.g, out.color.b, out.color.a = m.color.r, m.color.g, m.color.b, m.color.a
    out.points = [Point(x=x, y=y, z=z) for x, y, z in m.points]
    out.text = m.text
    return out


class MarkersNode(RoverNode):
    """The marker scenes of the run (graph tool ``rover_markers``)."""

    NODE = 'rover_markers'

    def __init__(self, **kwargs: Any) -> None:
        super().__init__(**kwargs)
        self.scene = build_scene(self.values)
        self.ekf = SlamStepper(slam_apply_scenario(slam_values(self.values)))
        self.slam = self.ekf.slam  # the EKF copy (its landmark covariances draw the ellipses)
        truth_topic = self.values['ground_truth_topic']
        keys = ('odometry', 'detections', 'pose', 'landmarks', 'rough') + (
            ('truth',) if truth_topic else ()
        )
        self.sync: ExactTimeSynchronizer[Any] = ExactTimeSynchronizer(keys, queue_size=200)
        self.pubs = {scene: self.create_publisher(MarkerArray, graph.topic(key).name, VIZ_QOS)
                     for scene, key in VIZ_KEYS.items()}
        self.scenes_published = 0
        self.slam_disagrees = 0
        for key, cb in (('odometry', self.on_odometry),
                        ('landmark_detections', self.on_detections),
                        ('slam_pose', self.on_pose), ('slam_landmarks', self.on_landmarks),
                        ('rough_terrain', self.on_rough)):
            self.subscribe(key, cb)
        if truth_topic:
            self.subscribe('ground_truth', self.on_truth, topic_name=truth_topic)
        if self.values['hazards_topic']:
            self.subscribe('hazards', self.on_hazards, topic_name=self.values['hazards_topic'])
        self.running = True

    def validate(self, values: Mapping[str, Any]) -> None:
        """Build a candidate scene and EKF copy (raises on invalid values)."""
        build_scene(values)
        build_slam(slam_apply_scenario(slam_values(values)))

    # -- inputs (decoded and checked by the topics' codecs, as the nodes do) ------------
    def on_odometry(self, t_ns: int, value: Odometry) -> None:
        """Take one odometry message."""
        self.offer('odometry', t_ns, value)

    def on_detections(self, t_ns: int, value: Sequence[tuple[float, float]]) -> None:
        """Take one scan of landmark detections as (range, bearing) pairs."""
        self.offer('detections', t_ns, value)

    def on_pose(self, t_ns: int, value: SlamPose) -> None:
        """Take one SLAM pose."""
        self.offer('pose', t_ns, value.pose)

    def on_landmarks(self, t_ns: int, value: Sequence[tuple[float, float]]) -> None:
        """Take one SLAM map (landmark positions)."""
        self.offer('landmarks', t_ns, list(value))

    def on_rough(self, t_ns: int, value: RoughTerrain) -> None:
        """Take one rough-terrain flag."""
        self.offer('rough', t_ns, value.detected)

    def on_truth(self, t_ns: int, value: Pose2D) -> None:
        """Take one true pose (drawn as the true path)."""
        self.offer('truth', t_ns, (value.x_m, value.y_m))

    def on_hazards(self, _t_ns: int, value: Sequence[tuple[float, float]]) -> None:
        """Take the mapped hazards (they replace the detection onsets)."""
        self.scene.external_hazards = list(value)

    # -- one step -------------------------------------------------------------------------
    def step(self, t_ns: int, g: Mapping[str, Any]) -> None:
        """Run the EKF copy on one complete step and publish the scenes when due."""
        self.ekf.step(t_ns, g['odometry'], g['detections'])
        own = self.slam.pose
        x, y, psi = g['pose']
        err = math.hypot(float(own[0]) - x, float(own[1]) - y)
        covs = None
        if err <= self.values['slam_check_tolerance_m'] and len(self.slam.landmarks) == len(
            g['landmarks']
        ):
            covs = [c.tolist() for c in self.slam.landmark_covs]
        else:
            self.slam_disagrees += 1
            self.warn_limited(
                'slam_check',
                f'no landmark ellipses: this node\'s EKF copy is {err:.3g} m from '
                '/slam/pose (give it the SLAM node\'s parameters as slam.*)',
                period_s=10.0,
            )
        scenes = self.scene.step(
            t_ns,
            slam_pose=(x, y, psi),
            detected=g['rough'],
            landmarks=g['landmarks'],
            landmark_covs=covs,
            true_pose=g.get('truth'),
        )
        if scenes is None:
            return
        sec, nsec = codec.ns_to_stamp(t_ns)
        for scene, markers in scenes.items():
            self.pubs[scene].publish(MarkerArray(markers=[to_msg(m, sec, nsec) for m in markers]))
        self.scenes_published += 1


def main(args: list[str] | None = None) -> int:
    """Run the marker node (ros2 run entry point)."""
    return run_node(MarkersNode, args)


if __name__ == '__main__':
    raise SystemExit(main())
