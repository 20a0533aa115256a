"""The rover graph in one table: every topic and every node (pure: no rclpy).

This is the only module that spells a topic name (``test/test_graph_table.py`` enforces
it). Nodes, launcher, monitor, recorder, figures, offline replay and the headless runner
all read it, so adding a topic is one edit here.

Topic names are relative (issue 10): in the default namespace ``/`` the topic ``slam_pose``
is ``/slam/pose``; ``-r __ns:=/rover1`` moves it to ``/rover1/slam/pose``.

QoS kinds (the profiles are in ``rover_common.ros.QOS``):

* ``step``: offered reliable, transient-local, keep-last 1000; requested reliable,
  volatile, keep-last 1000 (accepts any reliable publisher);
* ``clock``: the same pair, for the simulator's clock;
* ``ready``: the start barrier's announcements, transient-local on both sides.
"""
from __future__ import annotations

import importlib
from dataclasses import dataclass, field
from typing import Any, Callable, Mapping, Sequence, cast

__all__ = [
    'GraphError', 'MONITOR_INPUTS', 'NODES', 'NodeEntry', 'TOOLS', 'TOPICS', 'Topic',
    'default_name', 'node', 'publishers_of', 'readers_of', 'topic', 'topic_by_name',
    'topics_of_type',
]


class GraphError(KeyError):
    """An unknown topic or node key."""


@dataclass(frozen=True)
class Topic:
    """One topic of the graph.

    ``key`` is the short name code uses, ``name`` the relative ROS name, ``type`` the ROS
    message type, ``frame_id`` the frame its header carries (None: no header),
    ``array_limit`` the parameter of the reading node that bounds its array length
    (longer arrays are dropped), ``fields`` what the message carries, with units.
    """

    key: str
    name: str
    type: str
    frame_id: str | None
    fields: str
    qos: str = 'step'
    array_limit: str | None = None
    recorded: bool = True

    @property
    def default_name(self) -> str:
        """The fully qualified name in the default namespace ``/``."""
        return '/' + self.name


MAP, BASE = 'map', 'base_link'

TOPICS: dict[str, Topic] = {t.key: t for t in (
    Topic('clock', 'clock', 'rosgraph_msgs/msg/Clock', None,
          'simulated time t_k = k dT', qos='clock'),
    Topic('ground_truth', 'rover/ground_truth', 'geometry_msgs/msg/PoseStamped', MAP,
          'true pose: position x, y [m], yaw psi [rad] as a quaternion'),
    Topic('ground_truth_twist', 'rover/ground_truth_twist', 'geometry_msgs/msg/TwistStamped',
          BASE, 'true speed linear.x = v [m/s], yaw rate angular.z = omega [rad/s]'),
    Topic('odometry', 'rover/odometry', 'geometry_msgs/msg/TwistStamped', BASE,
          'track odometry: noisy V [m/s] in linear.x, omega [rad/s] in angular.z'),
    Topic('landmark_detections', 'rover/landmark_detections', 'geometry_msgs/msg/PoseArray',
          BASE, 'one point (r cos phi, r sin phi) [m] per detection (eqs. 39-40)',
          array_limit='max_detections_in_message'),
    Topic('disturbance', 'observer/disturbance', 'geometry_msgs/msg/AccelStamped', BASE,
          'linear.x = z_t1_hat [m/s^2], angular.z = z_r1_hat [rad/s^2] (eqs. 29-31)'),
    Topic('rough_terrain', 'observer/rough_terrain', 'geometry_msgs/msg/Vector3Stamped', BASE,
          'x = 1 detected / 0, y = |z_t1_hat| [m/s^2], z = threshold [m/s^2]'),
    Topic('slam_pose', 'slam/pose', 'geometry_msgs/msg/PoseWithCovarianceStamped', MAP,
          'EKF pose x, y [m], yaw [rad]; covariance over (x, y, rot_z)'),
    Topic('slam_landmarks', 'slam/landmarks', 'geometry_msgs/msg/PoseArray', MAP,
          'confirmed landmark positions x, y [m]', array_limit='max_map_landmarks'),
    Topic('setpoint', 'guidance/setpoint', 'geometry_msgs/msg/PoseStamped', MAP,
          'x_c, y_c [m] (eqs. 27-28), yaw psi_c [rad] (eq. 26)'),
    Topic('velocity', 'guidance/velocity', 'geometry_msgs/msg/TwistStamped', MAP,
          'linear = (v_x, v_y) [m/s] of eqs. 23-24; exactly zero = goal reached (hold)'),
    Topic('hazards', 'guidance/hazards', 'geometry_msgs/msg/PoseArray', MAP,
          'remembered hazard points x, y [m]'),
    Topic('thrust', 'control/thrust', 'geometry_msgs/msg/WrenchStamped', BASE,
          'force.x = U_c [N], torque.z = -M_c [N m] (eqs. 13, 19)'),
    Topic('viz_map', 'viz/map', 'visualization_msgs/msg/MarkerArray', None,
          'true map: regions, landmarks, start, goal (for a viewer)'),
    Topic('viz_landmarks', 'viz/landmarks', 'visualization_msgs/msg/MarkerArray', None,
          'estimated landmarks with 95 % ellipses'),
    Topic('viz_hazards', 'viz/hazards', 'visualization_msgs/msg/MarkerArray', None,
          'hazard discs as guidance sees them'),
    Topic('viz_path', 'viz/path', 'visualization_msgs/msg/MarkerArray', None,
          'true and estimated paths, pose ellipse'),
    Topic('ready', 'rover/ready', 'std_msgs/msg/String', None,
          'start barrier: names of the nodes whose inputs are matched', qos='ready',
          recorded=False),
)}


@dataclass(frozen=True)
class NodeEntry:
    """One node of the graph.

    ``specs`` and ``stepper`` are ``module:attribute`` references, imported on use (so this
    table stays importable without the node packages): the node's ParamSpecs and the
    function that builds its stepper from resolved values (it applies the scenario); for a
    tool, the function that builds what the node drives. ``scenario_keys``
    are the parameters a scenario file sets for it. ``inputs`` and ``outputs`` are topic keys.
    Its ``ros2 run`` executable has the node's name.
    """

    name: str
    package: str
    module: str
    class_name: str
    specs: str
    stepper: str
    inputs: tuple[str, ...]
    outputs: tuple[str, ...]
    scenario_keys: frozenset[str] = field(default_factory=frozenset)

    def param_specs(self) -> Sequence[Any]:
        """Return the node's ParamSpecs."""
        return cast(Sequence[Any], _load(self.specs))

    def build_stepper(self, values: Mapping[str, Any]) -> Any:
        """Return the node's stepper built from resolved values (raises the core's error)."""
        return _load(self.stepper)(values)

    def node_class(self) -> Callable[..., Any]:
        """Return the rclpy node class (imports rclpy)."""
        return cast(Callable[..., Any], _load(f'{self.module}:{self.class_name}'))


def _load(ref: str) -> Any:
    module, _, attr = ref.partition(':')
    return getattr(importlib.import_module(module), attr)


# In step order: the simulator publishes step k, the chain computes the command for it.
NODES: dict[str, NodeEntry] = {n.name: n for n in (
    NodeEntry('simulator', 'rover_sim', 'rover_sim.simulator_node', 'SimulatorNode',
              'rover_sim.settings:SIM_SPECS', 'rover_sim.stepper:build_sim_stepper',
              inputs=('thrust',),
              outputs=('clock', 'ground_truth', 'ground_truth_twist', 'odometry'),
              scenario_keys=frozenset({'seed', 'start_pose', 'rough_regions', 'duration_s'})),
    NodeEntry('range_bearing_sensor', 'rover_sim', 'rover_sim.sensor_node', 'SensorNode',
              'rover_sim.settings:SENSOR_SPECS', 'rover_sim.stepper:build_sensor_stepper',
              inputs=('ground_truth',), outputs=('landmark_detections',),
              scenario_keys=frozenset({'seed', 'landmarks'})),
    NodeEntry('dac_observer', 'rover_observer', 'rover_observer.observer_node', 'ObserverNode',
              'rover_observer.settings:OBSERVER_SPECS',
              'rover_observer.stepper:build_observer_stepper',
              inputs=('odometry', 'thrust'), outputs=('disturbance', 'rough_terrain')),
    NodeEntry('ekf_slam', 'rover_slam', 'rover_slam.slam_node', 'SlamNode',
              'rover_slam.settings:SLAM_SPECS', 'rover_slam.stepper:build_slam_stepper',
              inputs=('odometry', 'landmark_detections'),
              outputs=('slam_pose', 'slam_landmarks'),
              scenario_keys=frozenset({'initial_pose'})),
    NodeEntry('potential_guidance', 'rover_guidance', 'rover_guidance.guidance_node',
              'GuidanceNode', 'rover_guidance.settings:GUIDANCE_SPECS',
              'rover_guidance.stepper:build_guidance_stepper',
              inputs=('slam_pose', 'slam_landmarks', 'disturbance', 'rough_terrain'),
              outputs=('setpoint', 'velocity', 'hazards'),
              scenario_keys=frozenset({'goal'})),
    NodeEntry('di_controller', 'rover_control', 'rover_control.controller_node',
              'ControllerNode', 'rover_control.settings:CONTROLLER_SPECS',
              'rover_control.stepper:build_controller_stepper',
              inputs=('slam_pose', 'setpoint', 'velocity', 'disturbance', 'odometry'),
              outputs=('thrust',)),
)}

# Nodes outside the autonomy chain: viewers and tools (not in the headless runner).
TOOLS: dict[str, NodeEntry] = {n.name: n for n in (
    NodeEntry('rover_markers', 'rover_bringup', 'rover_bringup.markers_node', 'MarkersNode',
              'rover_bringup.markers_node:SPECS', 'rover_bringup.markers_node:build_scene',
              inputs=('odometry', 'landmark_detections', 'slam_pose', 'slam_landmarks',
                      'rough_terrain', 'hazards', 'ground_truth'),
              outputs=('viz_map', 'viz_landmarks', 'viz_hazards', 'viz_path')),
    NodeEntry('foxglove_bridge', 'rover_bringup', 'rover_bringup.foxglove_bridge',
              'FoxgloveBridgeNode', 'rover_bringup.foxglove_bridge:BRIDGE_SPECS',
              'rover_bringup.foxglove_bridge:validate_values', inputs=(), outputs=()),
)}

# What the launcher's monitor assembles into a trajectory row per step.
MONITOR_INPUTS: tuple[str, ...] = ('ground_truth', 'ground_truth_twist', 'slam_pose',
                                   'slam_landmarks', 'disturbance', 'rough_terrain',
                                   'setpoint', 'velocity', 'thrust')


def topic(key: str) -> Topic:
    """Return the topic with this key; GraphError names the known keys."""
    try:
        return TOPICS[key]
    except KeyError:
        raise GraphError(f'unknown topic {key!r}; known: {", ".join(TOPICS)}') from None


def node(name: str) -> NodeEntry:
    """Return the node with this name; GraphError names the known nodes."""
    try:
        return NODES[name] if name in NODES else TOOLS[name]
    except KeyError:
        known = ', '.join([*NODES, *TOOLS])
        raise GraphError(f'unknown node {name!r}; known: {known}') from None


def default_name(key: str) -> str:
    """``'slam_pose'`` -> ``'/slam/pose'`` (the name in the default namespace)."""
    return topic(key).default_name


def topic_by_name(name: str) -> Topic:
    """Return the topic whose relative or default-namespace name is ``name``."""
    bare = name.lstrip('/')
    for t in TOPICS.values():
        if t.name == bare:
            return t
    raise GraphError(f'no topic named {name!r} in the graph table')


def topics_of_type(*, recorded: bool = True) -> dict[str, str]:
    """Default-namespace name -> ROS type, of every recorded topic (or of all)."""
    return {t.default_name: t.type for t in TOPICS.values() if t.recorded or not recorded}


def publishers_of(key: str) -> list[str]:
    """Names of the nodes that publish topic ``key``."""
    return [n.name for n in NODES.values() if key in n.outputs]


def readers_of(key: str) -> list[str]:
    """Names of the nodes that read topic ``key``."""
    return [n.name for n in NODES.values() if key in n.inputs]
