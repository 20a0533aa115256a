"""Run one node under test in its own rclpy context (shared by test_nodes and test_bad_input).

Provides test publishers and collectors, bounded waits, hand-made inputs and reference
computations.

Each ``NodeCase`` describes a node: its input topics (payload of step k -> message), its output
topics (message -> comparable tuple) and a ``Reference`` that computes the expected outputs of
step k with the node's core directly, from the same payloads.
"""
from __future__ import annotations

import math
import time
import uuid
from dataclasses import dataclass, field
from typing import Any, Callable, Iterable, Mapping

import numpy as np
import rclpy
from geometry_msgs.msg import (AccelStamped, Pose, PoseArray, PoseStamped,
                               PoseWithCovarianceStamped, TwistStamped, Vector3Stamped,
                               WrenchStamped)
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.node import Node
from rclpy.parameter import Parameter
from rclpy.signals import SignalHandlerOptions
from rosgraph_msgs.msg import Clock

from rover_common import codec
from rover_common.params import resolve
from rover_common.ros import STEP_QOS

DT_S = 0.09
STEP_NS = codec.step_time_ns(1, DT_S)


def t_ns(k: int) -> int:
    return codec.step_time_ns(k, DT_S)


# -- harness ------------------------------------------------------------------------------
class Harness:
    """A fresh context + executor; the node(s) under test and a probe node for test topics."""

    def __init__(self) -> None:
        self.context = Context()
        rclpy.init(context=self.context, signal_handler_options=SignalHandlerOptions.NO)
        self.executor = SingleThreadedExecutor(context=self.context)
        self.probe = rclpy.create_node(f'probe_{uuid.uuid4().hex[:8]}', context=self.context)
        self.executor.add_node(self.probe)
        self.nodes: list[Node] = [self.probe]
        self.pubs: dict[str, Any] = {}
        self.got: dict[str, list[Any]] = {}

    def start(self, cls: type, **params: Any) -> Any:
        node = cls(context=self.context,
                   parameter_overrides=[Parameter(k, value=v) for k, v in params.items()])
        self.executor.add_node(node)
        self.nodes.append(node)
        return node

    def publisher(self, topic: str, typ: type, qos: Any = STEP_QOS) -> Any:
        if topic not in self.pubs:
            self.pubs[topic] = self.probe.create_publisher(typ, topic, qos)
        return self.pubs[topic]

    def collect(self, topic: str, typ: type, qos: Any = STEP_QOS) -> list[Any]:
        if topic not in self.got:
            self.got[topic] = []
            self.probe.create_subscription(typ, topic, self.got[topic].append, qos)
        return self.got[topic]

    def publish(self, topic: str, msg: Any) -> None:
        self.pubs[topic].publish(msg)

    def spin_until(self, condition: Callable[[], bool], timeout_s: float = 15.0) -> bool:
        deadline = time.monotonic() + timeout_s
        while not condition():
            if time.monotonic() > deadline:
                return condition()
            self.executor.spin_once(timeout_sec=0.05)
        return True

    def spin_for(self, duration_s: float) -> None:
        """Spin a bounded time: lets in-flight messages arrive before a negative check."""
        deadline = time.monotonic() + duration_s
        while time.monotonic() < deadline:
            self.executor.spin_once(timeout_sec=0.02)

    def wait_matched(self, topics: Iterable[str], timeout_s: float = 15.0) -> None:
        for topic in topics:
            pub = self.pubs[topic]
            assert self.spin_until(lambda: pub.get_subscription_count() > 0, timeout_s), \
                f'nobody subscribed to {topic} within {timeout_s} s'

    def close(self) -> None:
        for node in reversed(self.nodes):
            try:
                self.executor.remove_node(node)
                node.destroy_node()
            except Exception:  # noqa: BLE001 - keep tearing down
                pass
        self.executor.shutdown(timeout_sec=1.0)
        rclpy.try_shutdown(context=self.context)


def stamp_of(msg: Any) -> int:
    return codec.stamp_to_ns(msg.header.stamp.sec, msg.header.stamp.nanosec)


def at(msgs: list[Any], k_ns: int) -> list[Any]:
    return [m for m in msgs if stamp_of(m) == k_ns]


def non_finite(msg: Any, path: str = '') -> list[str]:
    """Paths of every non-finite float anywhere in a message (recursively)."""
    bad: list[str] = []
    if hasattr(msg, 'get_fields_and_field_types'):
        for name in msg.get_fields_and_field_types():
            bad += non_finite(getattr(msg, name), f'{path}.{name}')
    elif isinstance(msg, float):
        if not math.isfinite(msg):
            bad.append(path)
    elif isinstance(msg, (list, tuple, np.ndarray)) or type(msg).__name__ == 'array':
        for i, v in enumerate(msg):
            bad += non_finite(v if not isinstance(v, np.floating) else float(v), f'{path}[{i}]')
    return bad


# -- messages -----------------------------------------------------------------------------
def _header(msg: Any, k: int, frame: str) -> Any:
    sec, nsec = codec.ns_to_stamp(t_ns(k))
    msg.header.stamp.sec, msg.header.stamp.nanosec, msg.header.frame_id = sec, nsec, frame
    return msg


def _set_yaw(o: Any, psi: float) -> None:
    o.x, o.y, o.z, o.w = codec.yaw_to_quaternion(psi)


def twist_msg(k: int, p: tuple[float, float], frame: str = 'base_link') -> TwistStamped:
    m = _header(TwistStamped(), k, frame)
    m.twist.linear.x, m.twist.angular.z = p
    return m


def velocity_msg(k: int, p: tuple[float, float]) -> TwistStamped:
    m = _header(TwistStamped(), k, 'map')
    m.twist.linear.x, m.twist.linear.y = p
    return m


def wrench_msg(k: int, p: tuple[float, float]) -> WrenchStamped:
    m = _header(WrenchStamped(), k, 'base_link')
    m.wrench.force.x, m.wrench.torque.z = codec.thrust_to_wrench(*p)
    return m


def pose_msg(k: int, p: tuple[float, float, float]) -> PoseStamped:
    m = _header(PoseStamped(), k, 'map')
    m.pose.position.x, m.pose.position.y = p[0], p[1]
    _set_yaw(m.pose.orientation, p[2])
    return m


def pwcs_msg(k: int, p: tuple[float, float, float]) -> PoseWithCovarianceStamped:
    m = _header(PoseWithCovarianceStamped(), k, 'map')
    m.pose.pose.position.x, m.pose.pose.position.y = p[0], p[1]
    _set_yaw(m.pose.pose.orientation, p[2])
    return m


def points_msg(k: int, p: list[tuple[float, float]], frame: str) -> PoseArray:
    m = _header(PoseArray(), k, frame)
    for x, y in p:
        pose = Pose()
        pose.position.x, pose.position.y = x, y
        pose.orientation.w = 1.0
        m.poses.append(pose)
    return m


def accel_msg(k: int, p: tuple[float, float]) -> AccelStamped:
    m = _header(AccelStamped(), k, 'base_link')
    m.accel.linear.x, m.accel.angular.z = p
    return m


def rough_msg(k: int, p: tuple[float, float, float]) -> Vector3Stamped:
    m = _header(Vector3Stamped(), k, 'base_link')
    m.vector.x, m.vector.y, m.vector.z = p
    return m


def clock_msg(ns: int) -> Clock:
    sec, nsec = codec.ns_to_stamp(ns)
    m = Clock()
    m.clock.sec, m.clock.nanosec = sec, nsec
    return m


# -- inputs of step k (hand-made, deterministic) ----------------------------------------------
def odometry_payload(k: int) -> tuple[float, float]:
    return 0.04 + 0.002 * math.sin(0.3 * k), 0.01 * math.cos(0.2 * k)


def thrust_payload(k: int) -> tuple[float, float]:
    return 0.05 + 0.02 * math.sin(0.25 * k), 0.0004 * math.cos(0.15 * k)


def truth_payload(k: int) -> tuple[float, float, float]:
    return (1.0 + 0.4 * math.sin(0.05 * k), 3.0 + 0.3 * math.sin(0.03 * k),
            math.remainder(0.07 * k, 2 * math.pi))


def est_pose_payload(k: int) -> tuple[float, float, float]:
    x, y, psi = truth_payload(k)
    return x + 0.01, y - 0.02, math.remainder(psi + 0.05, 2 * math.pi)


def detections_payload(k: int) -> list[tuple[float, float]]:
    return [(1.0 + 0.002 * math.sin(k), 0.5 - 0.1 * math.sin(0.1 * k)),
            (2.0, -0.8 + 0.003 * math.cos(k))]


def landmarks_payload(k: int) -> list[tuple[float, float]]:
    return [(1.6, 1.9), (2.6, 4.6)] + ([(3.6, 2.3)] if k % 5 > 2 else [])


def disturbance_payload(k: int) -> tuple[float, float]:
    return 0.3 * math.sin(0.2 * k), 0.05 * math.cos(0.1 * k)


def rough_payload(k: int) -> tuple[float, float, float]:
    z = abs(disturbance_payload(k)[0])
    return (1.0 if k % 9 in (4, 5, 6) else 0.0), z, 0.4


def setpoint_payload(k: int) -> tuple[float, float, float]:
    x, y, psi = est_pose_payload(k)
    return (x + 0.2, y + 0.05 * math.sin(k),
            math.remainder(psi + 0.3 * math.sin(0.1 * k), 2 * math.pi))


def velocity_payload(k: int) -> tuple[float, float]:
    return (0.0, 0.0) if k % 7 == 6 else (0.05 + 0.01 * math.sin(k), 0.01)


# -- node cases ---------------------------------------------------------------------------
@dataclass
class TopicIn:
    typ: type
    frame: str
    payload: Callable[[int], Any]
    to_msg: Callable[[int, Any], Any]
    fields: dict[str, Callable[[Any, float], None]]   # every value the node uses -> setter
    quaternion: Callable[[Any], Any] | None = None     # -> the orientation the node reads
    array: bool = False                                # a PoseArray (empty is valid)


@dataclass
class NodeCase:
    name: str
    cls: type
    inputs: dict[str, TopicIn]
    outputs: dict[str, tuple[type, Callable[[Any], Any]]]
    reference: Callable[[Mapping[str, Any]], Any]      # params -> Reference
    params: dict[str, Any] = field(default_factory=dict)
    output_offset: int = 0                             # output stamp = input step + offset
    specs: Any = None


def _s(path: str) -> Callable[[Any, float], None]:
    """Setter for a dotted attribute path; ``poses[0]`` / ``poses[-1]`` index a sequence."""
    parts = path.split('.')

    def setter(msg: Any, value: float) -> None:
        obj = msg
        for part in parts[:-1]:
            if '[' in part:
                name, idx = part[:-1].split('[')
                obj = getattr(obj, name)[int(idx)]
            else:
                obj = getattr(obj, part)
        setattr(obj, parts[-1], value)
    return setter


def _fields(*paths: str) -> dict[str, Callable[[Any, float], None]]:
    return {p: _s(p) for p in paths}


ODOM_IN = TopicIn(TwistStamped, 'base_link', odometry_payload, twist_msg,
                  _fields('twist.linear.x', 'twist.angular.z'))
THRUST_IN = TopicIn(WrenchStamped, 'base_link', thrust_payload, wrench_msg,
                    _fields('wrench.force.x', 'wrench.torque.z'))
PWCS_IN = TopicIn(PoseWithCovarianceStamped, 'map', est_pose_payload, pwcs_msg,
                  _fields('pose.pose.position.x', 'pose.pose.position.y',
                          'pose.pose.orientation.z', 'pose.pose.orientation.w'),
                  quaternion=lambda m: m.pose.pose.orientation)
DIST_IN = TopicIn(AccelStamped, 'base_link', disturbance_payload, accel_msg,
                  _fields('accel.linear.x', 'accel.angular.z'))


# -- references (the cores, called directly) --------------------------------------------
def _yq(psi: float) -> tuple[float, float]:
    q = codec.yaw_to_quaternion(psi)
    return q[2], q[3]


class SimReference:
    def __init__(self, params: Mapping[str, Any]) -> None:
        from rover_sim.settings import (ODOMETRY_STREAM, SIM_SPECS, apply_scenario, build_sim,
                                        rng_stream)
        v, _ = apply_scenario(resolve(SIM_SPECS, params))
        self.core = build_sim(v)
        self.rng = rng_stream(v['seed'], ODOMETRY_STREAM)
        self.state = self.core.start
        self.initial = self._outputs()  # step 0, published before any command

    def _outputs(self) -> dict[str, Any]:
        from rover_sim.dynamics import measure_odometry
        s = self.state
        odo = measure_odometry(s, self.core.odometry_noise, self.rng)
        return {'/rover/ground_truth': (s.x_m, s.y_m, *_yq(s.psi_rad)),
                '/rover/ground_truth_twist': (s.v_mps, s.omega_radps),
                '/rover/odometry': (odo.speed_mps, odo.yaw_rate_radps)}

    def expected(self, k: int, p: Mapping[str, Any]) -> dict[str, Any]:
        from rover_sim.dynamics import thrusts_from_force_moment
        u_c, m_c = codec.wrench_to_thrust(*codec.thrust_to_wrench(*p['/control/thrust']))
        inputs = thrusts_from_force_moment(u_c_n=u_c, m_c_nm=m_c,
                                           half_gauge_b_m=self.core.dynamics.rover.half_gauge_b_m)
        self.state = self.core.dynamics.step(self.state, inputs, self.core.dt_s)
        return self._outputs()


class SensorReference:
    def __init__(self, params: Mapping[str, Any]) -> None:
        from rover_sim.settings import (SENSOR_SPECS, SENSOR_STREAM, apply_scenario, build_sensor,
                                        rng_stream)
        v, _ = apply_scenario(resolve(SENSOR_SPECS, params))
        self.sensor = build_sensor(v)
        self.rng = rng_stream(v['seed'], SENSOR_STREAM)

    def expected(self, k: int, p: Mapping[str, Any]) -> dict[str, Any]:
        x, y, psi = p['/rover/ground_truth']
        dets = self.sensor.observe(x, y, codec.yaw_through_quaternion(psi), self.rng)
        return {'/rover/landmark_detections':
                tuple(codec.range_bearing_to_point(d.range_m, d.bearing_rad) for d in dets)}


class ObserverReference:
    def __init__(self, params: Mapping[str, Any]) -> None:
        from rover_observer.settings import OBSERVER_SPECS
        from rover_observer.stepper import ObserverStepper
        self.values = resolve(OBSERVER_SPECS, params)
        self.stepper = ObserverStepper(self.values)
        self.prev_thrust: Any = None

    def expected(self, k: int, p: Mapping[str, Any]) -> dict[str, Any]:
        from rover_common.messages import Odometry, Thrust
        o = self.stepper.step(t_ns(k), Odometry(*p['/rover/odometry']), self.prev_thrust)
        self.prev_thrust = Thrust(*codec.wrench_to_thrust(
            *codec.thrust_to_wrench(*p['/control/thrust'])))
        return {'/observer/disturbance': (o.z_t1_hat, o.z_r1_hat),
                '/observer/rough_terrain': (1.0 if o.detected else 0.0, abs(o.z_t1_hat),
                                            o.rough_terrain.threshold_mps2)}


class SlamReference:
    def __init__(self, params: Mapping[str, Any]) -> None:
        from rover_slam.settings import SLAM_SPECS, apply_scenario, build_slam
        self.slam = build_slam(apply_scenario(resolve(SLAM_SPECS, params)))
        self.prev: tuple[float, float] | None = None

    def expected(self, k: int, p: Mapping[str, Any]) -> dict[str, Any]:
        from rover_slam.stepper import slam_step
        obs = [codec.point_to_range_bearing(x, y) for x, y in p['/rover/landmark_detections']]
        slam_step(self.slam, previous_odometry=self.prev, dt_s=DT_S, observations=obs,
                  odometry=p['/rover/odometry'])
        self.prev = p['/rover/odometry']
        x, c = self.slam.pose, self.slam.pose_cov
        idx = (0, 1, 2)
        return {'/slam/pose': (float(x[0]), float(x[1]), *_yq(float(x[2])),
                               tuple(float(c[i, j]) for i in idx for j in idx)),
                '/slam/landmarks': tuple((float(a), float(b)) for a, b in self.slam.landmarks)}


class GuidanceReference:
    def __init__(self, params: Mapping[str, Any]) -> None:
        from rover_guidance.settings import GUIDANCE_SPECS, apply_scenario, build_guidance
        self.guidance = build_guidance(apply_scenario(resolve(GUIDANCE_SPECS, params)))

    def expected(self, k: int, p: Mapping[str, Any]) -> dict[str, Any]:
        x, y, psi = p['/slam/pose']
        cmd = self.guidance.step(x_m=x, y_m=y, psi_rad=codec.yaw_through_quaternion(psi),
                                 landmarks_xy=list(p['/slam/landmarks']),
                                 z_t1_hat=p['/observer/disturbance'][0],
                                 detected=p['/observer/rough_terrain'][0] == 1.0)
        return {'/guidance/setpoint': (cmd.x_c_m, cmd.y_c_m, *_yq(cmd.psi_c_rad)),
                '/guidance/velocity': (cmd.v_x_mps, cmd.v_y_mps),
                '/guidance/hazards': tuple(self.guidance.hazard_points())}


class ControllerReference:
    def __init__(self, params: Mapping[str, Any]) -> None:
        from rover_control.settings import CONTROLLER_SPECS, build_controller
        self.controller = build_controller(resolve(CONTROLLER_SPECS, params))

    def expected(self, k: int, p: Mapping[str, Any]) -> dict[str, Any]:
        x, y, psi = p['/slam/pose']
        x_c, y_c, psi_c = p['/guidance/setpoint']
        v_x, v_y = p['/guidance/velocity']
        z_t1, z_r1 = p['/observer/disturbance']
        speed, rate = p['/rover/odometry']
        cmd = self.controller.compute(x_m=x, y_m=y, psi_rad=codec.yaw_through_quaternion(psi),
                                      speed_mps=speed, yaw_rate_radps=rate, x_c_m=x_c, y_c_m=y_c,
                                      psi_c_rad=codec.yaw_through_quaternion(psi_c),
                                      z_t1_hat=z_t1, z_r1_hat=z_r1,
                                      hold=(v_x == 0.0 and v_y == 0.0))
        return {'/control/thrust': codec.thrust_to_wrench(cmd.u_c_n, cmd.m_c_nm)}


# -- output extraction ----------------------------------------------------------------------
def _truth_out(m: PoseStamped) -> Any:
    p, o = m.pose.position, m.pose.orientation
    return p.x, p.y, o.z, o.w


def _slam_pose_out(m: PoseWithCovarianceStamped) -> Any:
    p, o, c = m.pose.pose.position, m.pose.pose.orientation, m.pose.covariance
    six = (0, 1, 5)
    return p.x, p.y, o.z, o.w, tuple(float(c[a * 6 + b]) for a in six for b in six)


def _points_out(m: PoseArray) -> Any:
    return tuple((q.position.x, q.position.y) for q in m.poses)


def node_cases() -> dict[str, NodeCase]:
    from rover_control.controller_node import ControllerNode
    from rover_guidance.guidance_node import GuidanceNode
    from rover_observer.observer_node import ObserverNode
    from rover_sim.sensor_node import SensorNode
    from rover_sim.simulator_node import SimulatorNode
    from rover_slam.slam_node import SlamNode
    return {
        'simulator': NodeCase(
            'simulator', SimulatorNode, {'/control/thrust': THRUST_IN},
            {'/rover/ground_truth': (PoseStamped, _truth_out),
             '/rover/ground_truth_twist': (TwistStamped,
                                           lambda m: (m.twist.linear.x, m.twist.angular.z)),
             '/rover/odometry': (TwistStamped, lambda m: (m.twist.linear.x, m.twist.angular.z))},
            SimReference, params={'command_timeout_s': 300.0, 'startup_timeout_s': 300.0,
                                  'start_barrier_nodes': ''},
            output_offset=1),
        'range_bearing_sensor': NodeCase(
            'range_bearing_sensor', SensorNode,
            {'/rover/ground_truth': TopicIn(PoseStamped, 'map', truth_payload, pose_msg,
                                            _fields('pose.position.x', 'pose.position.y',
                                                    'pose.orientation.z', 'pose.orientation.w'),
                                            quaternion=lambda m: m.pose.orientation)},
            {'/rover/landmark_detections': (PoseArray, _points_out)}, SensorReference),
        'dac_observer': NodeCase(
            'dac_observer', ObserverNode,
            {'/rover/odometry': ODOM_IN, '/control/thrust': THRUST_IN},
            {'/observer/disturbance': (AccelStamped,
                                       lambda m: (m.accel.linear.x, m.accel.angular.z)),
             '/observer/rough_terrain': (Vector3Stamped,
                                         lambda m: (m.vector.x, m.vector.y, m.vector.z))},
            ObserverReference),
        'ekf_slam': NodeCase(
            'ekf_slam', SlamNode,
            {'/rover/odometry': ODOM_IN,
             '/rover/landmark_detections': TopicIn(
                 PoseArray, 'base_link', detections_payload,
                 lambda k, p: points_msg(k, p, 'base_link'),
                 _fields('poses[0].position.x', 'poses[-1].position.y'), array=True)},
            {'/slam/pose': (PoseWithCovarianceStamped, _slam_pose_out),
             '/slam/landmarks': (PoseArray, _points_out)},
            SlamReference),
        'potential_guidance': NodeCase(
            'potential_guidance', GuidanceNode,
            {'/slam/pose': PWCS_IN,
             '/slam/landmarks': TopicIn(PoseArray, 'map', landmarks_payload,
                                        lambda k, p: points_msg(k, p, 'map'),
                                        _fields('poses[0].position.x', 'poses[-1].position.y'),
                                        array=True),
             '/observer/disturbance': DIST_IN,
             '/observer/rough_terrain': TopicIn(Vector3Stamped, 'base_link', rough_payload,
                                                rough_msg,
                                                _fields('vector.x', 'vector.y', 'vector.z'))},
            {'/guidance/setpoint': (PoseStamped, _truth_out),
             '/guidance/velocity': (TwistStamped, lambda m: (m.twist.linear.x, m.twist.linear.y)),
             '/guidance/hazards': (PoseArray, _points_out)},
            GuidanceReference),
        'di_controller': NodeCase(
            'di_controller', ControllerNode,
            {'/slam/pose': PWCS_IN,
             '/guidance/setpoint': TopicIn(PoseStamped, 'map', setpoint_payload, pose_msg,
                                           _fields('pose.position.x', 'pose.position.y',
                                                   'pose.orientation.z', 'pose.orientation.w'),
                                           quaternion=lambda m: m.pose.orientation),
             '/guidance/velocity': TopicIn(TwistStamped, 'map', velocity_payload, velocity_msg,
                                           _fields('twist.linear.x', 'twist.linear.y')),
             '/observer/disturbance': DIST_IN,
             '/rover/odometry': ODOM_IN},
            {'/control/thrust': (WrenchStamped, lambda m: (m.wrench.force.x, m.wrench.torque.z))},
            ControllerReference),
    }


# -- driving a node step by step ------------------------------------------------------------
class Driver:
    """One node under test, its collectors, and its reference kept in step with it."""

    def __init__(self, case: NodeCase, *, params: Mapping[str, Any] | None = None,
                 harness: Harness | None = None) -> None:
        self.case = case
        self.params = {**case.params, **(params or {})}
        self.h = harness or Harness()
        try:
            for topic, spec in case.inputs.items():
                self.h.publisher(topic, spec.typ)
            self.out = {topic: self.h.collect(topic, typ)
                        for topic, (typ, _) in case.outputs.items()}
            self.node = self.h.start(case.cls, **self.params)
            names = {spec.name for spec in self.node.specs}
            self.ref = case.reference({k: v for k, v in self.params.items() if k in names})
            self.h.wait_matched(case.inputs)
            for topic in case.outputs:
                assert self.h.spin_until(lambda t=topic: self.h.probe.count_publishers(t) > 0)
            if case.output_offset:  # the simulator publishes step 0 before any input
                got = self.wait_outputs(-case.output_offset)
                for topic, (_, extract) in case.outputs.items():
                    assert ([extract(m) for m in got[topic]]
                            == [self.ref.initial[topic]]), f'{topic} step 0'
        except BaseException:
            self.h.close()
            raise
        self.k = 0

    def close(self) -> None:
        self.h.close()

    def send(self, k: int, topic: str, payload: Any = None,
             mutate: Callable[[Any], None] | None = None, stamp_k: int | None = None) -> None:
        spec = self.case.inputs[topic]
        msg = spec.to_msg(k if stamp_k is None else stamp_k,
                          spec.payload(k) if payload is None else payload)
        if mutate is not None:
            mutate(msg)
        self.h.publish(topic, msg)

    def outputs_at(self, k: int) -> dict[str, list[Any]]:
        ns = t_ns(k + self.case.output_offset)
        return {topic: at(msgs, ns) for topic, msgs in self.out.items()}

    def wait_outputs(self, k: int, timeout_s: float = 15.0) -> dict[str, Any]:
        ok = self.h.spin_until(lambda: all(self.outputs_at(k).values()), timeout_s)
        got = self.outputs_at(k)
        assert ok, f'{self.case.name}: no output for step {k} within {timeout_s} s ' \
                   f'(have {[t for t, v in got.items() if v]}; dropped {self.node.dropped})'
        return got

    def check_finite(self) -> None:
        for topic, msgs in self.out.items():
            for m in msgs:
                bad = non_finite(m)
                assert not bad, f'{self.case.name} published non-finite {bad} on {topic}'

    def step(self, k: int, payloads: Mapping[str, Any] | None = None,
             skip: Iterable[str] = ()) -> None:
        """Send step k's inputs (except ``skip``, already sent), check outputs against the core."""
        p = {t: spec.payload(k) for t, spec in self.case.inputs.items()}
        p.update(payloads or {})
        for topic in self.case.inputs:
            if topic not in skip:
                self.send(k, topic, p[topic])
        got = self.wait_outputs(k)
        expected = self.ref.expected(k, p)
        for topic, (_, extract) in self.case.outputs.items():
            assert len(got[topic]) == 1, f'{topic}: {len(got[topic])} messages for step {k}'
            assert extract(got[topic][0]) == expected[topic], f'{self.case.name} {topic} step {k}'
        self.check_finite()
        self.k = k + 1
