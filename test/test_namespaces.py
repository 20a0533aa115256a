"""Issue 10: standard QoS, relative names and namespaces, an external source.

Issue 10 items 1, 2, 5: standard QoS on the way in, relative names and namespaces, and the
autonomy nodes driven by an external source (the simulator off).

* A default-QoS publisher (``ros2 topic pub``'s: reliable, volatile, keep-last 10) reaches
  every node, the marker node, the monitor and the recorder.
* Two namespaced rovers in one process: each sees only its own topics, and each trajectory
  equals its own headless run bit for bit.
* SLAM, observer, guidance and controller fed by plain default-QoS publishers of odometry
  and landmark detections (with /clock and use_sim_time, or without a clock at all): the
  commands they return equal the headless runner's, step by step.
"""
from __future__ import annotations

import math
import time
from pathlib import Path
from typing import Any, Iterator

import pytest
import rclpy
from geometry_msgs.msg import Pose, PoseArray, PoseStamped, TwistStamped, WrenchStamped
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.parameter import Parameter
from rclpy.qos import DurabilityPolicy, QoSProfile
from rosgraph_msgs.msg import Clock

from support.graph_helpers import PARAMS, write_scenario
from support.ros_harness import Driver, Harness, node_cases
from rover_bringup.config import resolve_all
from rover_bringup.runner import run
from rover_bringup.launcher import LaunchConfig, launch_rovers, parse_rover, per_rover_path
from rover_common import codec, graph
from rover_common.names import normalize_namespace, resolve_topic

DEFAULT_QOS = QoSProfile(depth=10)  # rclpy's default = `ros2 topic pub`'s: reliable, volatile
CASES = node_cases()


def _scenario(path: Path, name: str, seed: int, x0: float, duration_s: float) -> Path:
    return write_scenario(path, name=f'ns_{name}', seed=seed, x0=x0, duration_s=duration_s)


def _spin(ex: Any, until: Any, timeout_s: float = 15.0) -> bool:
    end = time.monotonic() + timeout_s
    while not until():
        if time.monotonic() > end:
            return bool(until())
        ex.spin_once(timeout_sec=0.02)
    return True


# -- names -------------------------------------------------------------------------------
def test_namespace_helpers() -> None:
    assert normalize_namespace('') == normalize_namespace('/') == '/'
    assert normalize_namespace('rover1/') == '/rover1' and normalize_namespace('/a/b') == '/a/b'
    for bad in ('/1rover', '/ro-ver', '/a b'):
        with pytest.raises(ValueError):
            normalize_namespace(bad)
    assert resolve_topic('/', 'slam/pose') == '/slam/pose'
    assert resolve_topic('/rover1', 'slam/pose') == '/rover1/slam/pose'
    assert resolve_topic('/rover1', '/wheel/odom') == '/wheel/odom'
    assert parse_rover('rover2=s.yaml') == ('/rover2', 's.yaml')
    assert per_rover_path('bags/run.mcap', '/rover1') == 'bags/run_rover1.mcap'
    assert per_rover_path('bags/run', '/a/b') == 'bags/run_a_b'
    assert per_rover_path(None, '/x') is None
    from rover_bringup.figures import bag_namespace
    assert bag_namespace(['/clock', '/rover/ground_truth', '/slam/pose']) == ''
    assert bag_namespace(['/r1/clock', '/r1/slam/pose']) == '/r1'


def test_nodes_use_relative_names() -> None:
    """In '/rover1' every topic of every node is under /rover1; remapping moves one input."""
    ctx = Context()
    rclpy.init(context=ctx, args=['--ros-args', '-r', '__ns:=/rover1',
                                  '-r', 'rover/odometry:=/wheel/odom'])
    nodes = []
    try:
        for case in CASES.values():
            nodes.append(case.cls(context=ctx, parameter_overrides=[
                Parameter(k, value=v) for k, v in case.params.items()]))
        for node in nodes:
            names = [s.topic_name for s in node.subscriptions] + \
                [p.topic_name for p in node.publishers]
            ours = [n for n in names if n not in ('/rosout', '/parameter_events')]
            assert all(n.startswith('/rover1/') or n == '/wheel/odom' for n in ours), ours
            assert node.get_namespace() == '/rover1'
        subs = {s.topic_name for n in nodes for s in n.subscriptions}
        assert '/wheel/odom' in subs and '/rover1/rover/odometry' not in subs
        pubs = {p.topic_name for n in nodes for p in n.publishers}
        assert '/rover1/clock' in subs and '/rover1/clock' in pubs
        assert '/rover1/rover/ready' in pubs  # each rover has its own start barrier
    finally:
        for node in nodes:
            node.destroy_node()
        rclpy.try_shutdown(context=ctx)


# -- item 1: a default-QoS publisher's message reaches each node -------------------------------
@pytest.mark.parametrize('name', list(CASES))
def test_default_qos_publisher_reaches_node(name: str) -> None:
    h = Harness()
    case = CASES[name]
    for topic, spec in case.inputs.items():  # volatile publishers, as `ros2 topic pub`
        pub = h.publisher(topic, spec.typ, DEFAULT_QOS)
        assert pub.qos_profile.durability == DurabilityPolicy.VOLATILE
    d = Driver(case, harness=h)
    try:
        for k in range(4):
            d.step(k)  # outputs equal the core's, so every message got in
        assert not any(d.node.dropped.values()), d.node.dropped
        for sub in d.node.subscriptions:
            assert sub.qos_profile.durability in (DurabilityPolicy.VOLATILE,) or \
                sub.topic_name.endswith('/rover/ready'), (sub.topic_name, sub.qos_profile)
    finally:
        d.close()


def test_default_qos_publishers_match_markers_monitor_recorder(tmp_path: Path) -> None:
    """Side readers (marker node, launcher monitor, recorder) accept volatile publishers."""
    from rover_bringup.launcher import MonitorNode
    from rover_bringup.markers_node import MarkersNode
    from rover_bringup.recording import GRAPH_TOPICS, GraphRecorder
    from rover_bag.reader import get_message_class
    ctx = Context()
    rclpy.init(context=ctx)
    ex = SingleThreadedExecutor(context=ctx)
    probe = rclpy.create_node('probe_qos', context=ctx)
    pubs = {t: probe.create_publisher(get_message_class(typ), t, DEFAULT_QOS)
            for t, typ in GRAPH_TOPICS.items()}
    assert '/guidance/hazards' in pubs  # read by the marker node
    markers = MarkersNode(context=ctx)
    monitor = MonitorNode(context=ctx, duration_s=1.0, dt_s=0.09, goal=(7.0, 4.0),
                          no_progress_s=120.0, quiet=True)
    # the monitor ends a run as the headless runner does, no progress included
    assert (monitor.log.goal, monitor.log.end.no_progress_s) == ((7.0, 4.0), 120.0)
    rec = GraphRecorder(context=ctx, path=str(tmp_path / 'qos.mcap'))
    nodes = [probe, markers, monitor]
    for n in nodes + [rec.node]:
        ex.add_node(n)
    try:
        readers = [s for n in (markers, monitor) for s in n.subscriptions
                   if not s.topic_name.endswith('/rover/ready')
                   and s.topic_name not in ('/parameter_events',)]
        assert readers
        assert _spin(ex, lambda: all(s.get_publisher_count() > 0 for s in readers)), \
            [s.topic_name for s in readers if s.get_publisher_count() == 0]
        assert _spin(ex, lambda: not rec.recorder.unmatched()), rec.recorder.unmatched()
        truth = PoseStamped()
        truth.header.frame_id = 'map'
        truth.pose.orientation.w = 1.0
        assert _spin(ex, lambda: all(p.get_subscription_count() >= 1 for p in pubs.values()))
        topic = graph.default_name('ground_truth')
        pubs[topic].publish(truth)  # one volatile message reaches the monitor and the recorder
        assert _spin(ex, lambda: monitor.counts[topic] == 1
                     and rec.counts().get(topic, 0) == 1), (monitor.counts, rec.counts())
    finally:
        rec.close()
        for n in nodes:
            n.destroy_node()
        rclpy.try_shutdown(context=ctx)


# -- item 2: two namespaced rovers in one process ---------------------------------------------
def test_two_namespaced_rovers_in_one_process(tmp_path: Path) -> None:
    a = _scenario(tmp_path / 'a.yaml', 'a', 7, 1.3, 3.6)
    b = _scenario(tmp_path / 'b.yaml', 'b', 8, 1.2, 4.5)
    cfgs = [LaunchConfig(params=str(PARAMS), scenario=str(s), quiet=True, wall_timeout_s=120.0,
                         namespace=ns, record=str(tmp_path / f'bag_{ns.strip("/")}'))
            for ns, s in (('/rover1', a), ('/rover2', b))]
    results = launch_rovers(cfgs)
    for cfg, (summary, rows) in zip(cfgs, results):
        ns = cfg.namespace
        ref = run(resolve_all(PARAMS, cfg.scenario)).rows
        assert len(rows) == len(ref) > 30
        assert rows == ref, f'{ns}: trajectory differs from its headless run'
        g = summary['graph']
        assert g['namespace'] == ns and g['end_kind'] == 'duration'
        # neither sees the other's topics: everything it saw and recorded is its own, once
        assert all(t.startswith(ns + '/') for t in g['topic_counts_seen_by_monitor'])
        assert set(g['topic_counts_seen_by_monitor'].values()) == {len(rows)}
        rec = summary['recording']
        assert rec['lost'] == 0 and all(t.startswith(ns + '/') for t in rec['topics'])
        assert {c['recorded'] for c in rec['topics'].values()} == {len(rows)}
    from rover_bag import open_bag
    topics = {t.name for t in open_bag(str(tmp_path / 'bag_rover2')).info.topics}
    assert '/rover2/slam/pose' in topics and not any(t.startswith('/rover1') for t in topics)
    from rover_bringup.figures import RunData  # figures read a namespaced bag
    data = RunData.from_bag(open_bag(str(tmp_path / 'bag_rover2')))
    assert len(data.series['/slam/pose']) == len(results[1][1])
    assert list(data.series['/slam/pose']['x']) == [r['x_est_m'] for r in results[1][1]]


def test_namespaced_rover_many_processes_cli(tmp_path: Path) -> None:
    """A namespaced rover in many processes equals its headless run.

    `launcher --namespace /rover3 --processes many`: the children get `-r __ns:=/rover3`,
    the use_sim_time clock remap and a namespaced params file (with the launcher's values),
    and the trajectory still equals the headless run's.
    """
    import json
    import subprocess
    import sys
    sc = _scenario(tmp_path / 'm.yaml', 'm', 9, 1.3, 2.7)
    out = tmp_path / 'm.json'
    traj = tmp_path / 'm.csv'
    proc = subprocess.run([sys.executable, '-m', 'rover_bringup.launcher', '--quiet',
                           '--processes', 'many', '--namespace', 'rover3', '--scenario', str(sc),
                           '--json', str(out), '--trajectory', str(traj), '--wall-timeout', '120'],
                          capture_output=True, text=True, timeout=180)
    assert proc.returncode == 1, proc.stderr[-2000:]  # duration reached (short scenario)
    summary = json.loads(out.read_text())
    assert summary['graph']['namespace'] == '/rover3'
    assert all(t.startswith('/rover3/') for t in summary['graph']['topic_counts_seen_by_monitor'])
    ref = run(resolve_all(PARAMS, sc)).rows
    import csv
    with traj.open() as fh:
        got = list(csv.DictReader(fh))
    assert len(got) == len(ref) > 20
    for a, b in zip(got, ref):  # the CSV holds repr() floats: exact
        assert {k: float(v) for k, v in a.items()} == {k: float(b[k]) for k in a}


# -- item 5: the autonomy nodes driven by an external source -----------------------------------
@pytest.fixture(scope='module')
def external_world(tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[Any, Any]]:
    scenario = _scenario(tmp_path_factory.mktemp('ext') / 'ext.yaml', 'ext', 7, 1.3, 4.0)
    values = resolve_all(PARAMS, scenario)
    yield values, run(values).rows


@pytest.mark.parametrize('with_clock', [True, False], ids=['clock', 'no_clock'])
def test_autonomy_nodes_driven_by_external_source(external_world: tuple[Any, Any],
                                                  with_clock: bool) -> None:
    """The autonomy nodes driven by a robot stand-in equal the headless runner.

    A robot stand-in (the simulator's cores, no simulator node) publishes odometry and
    landmark detections -- and /clock when ``with_clock`` -- with plain default-QoS
    publishers in namespace /robot, and applies the /robot/control/thrust it gets back. The
    four nodes' commands and SLAM poses equal the headless runner's, bit for bit.
    """
    from rover_control.controller_node import ControllerNode
    from rover_guidance.guidance_node import GuidanceNode
    from rover_observer.observer_node import ObserverNode
    from rover_sim.dynamics import measure_odometry, thrusts_from_force_moment
    from rover_sim.settings import (ODOMETRY_STREAM, SENSOR_STREAM, apply_scenario, build_sensor,
                                    build_sim, rng_stream)
    from rover_slam.slam_node import SlamNode
    from geometry_msgs.msg import PoseWithCovarianceStamped
    values, ref = external_world
    steps = 30
    ctx = Context()
    rclpy.init(context=ctx, args=['--ros-args', '-r', '__ns:=/robot', '-r', '/clock:=clock'])
    ex = SingleThreadedExecutor(context=ctx)
    nodes: list[Any] = []
    try:
        for name, cls in (('dac_observer', ObserverNode), ('ekf_slam', SlamNode),
                          ('potential_guidance', GuidanceNode), ('di_controller', ControllerNode)):
            params = [Parameter(k, value=list(v) if isinstance(v, tuple) else v)
                      for k, v in values[name].items()]
            params.append(Parameter('use_sim_time', value=with_clock))
            nodes.append(cls(context=ctx, parameter_overrides=params))
        robot = rclpy.create_node('robot_driver', context=ctx)
        nodes.append(robot)
        for n in nodes:
            ex.add_node(n)
        pub_odom = robot.create_publisher(TwistStamped, 'rover/odometry', DEFAULT_QOS)
        pub_det = robot.create_publisher(PoseArray, 'rover/landmark_detections', DEFAULT_QOS)
        pub_clock = robot.create_publisher(Clock, 'clock', DEFAULT_QOS) if with_clock else None
        thrust: dict[int, tuple[float, float]] = {}
        poses: dict[int, tuple[float, float]] = {}

        def on_thrust(m: WrenchStamped) -> None:
            thrust[codec.stamp_to_ns(m.header.stamp.sec, m.header.stamp.nanosec)] = \
                codec.wrench_to_thrust(m.wrench.force.x, m.wrench.torque.z)

        def on_pose(m: PoseWithCovarianceStamped) -> None:
            p = m.pose.pose.position
            poses[codec.stamp_to_ns(m.header.stamp.sec, m.header.stamp.nanosec)] = (p.x, p.y)
        robot.create_subscription(WrenchStamped, 'control/thrust', on_thrust, DEFAULT_QOS)
        robot.create_subscription(PoseWithCovarianceStamped, 'slam/pose', on_pose, DEFAULT_QOS)
        assert pub_odom.topic_name == '/robot/rover/odometry'
        # the robot's own start barrier: every publisher matched (volatile: nothing is replayed)
        assert _spin(ex, lambda: pub_odom.get_subscription_count() == 3
                     and pub_det.get_subscription_count() == 1
                     and (pub_clock is None or pub_clock.get_subscription_count() >= 4))

        sim_v, _ = apply_scenario(values['simulator'])
        sim = build_sim(sim_v)
        sensor_v, _ = apply_scenario(values['range_bearing_sensor'])
        sensor = build_sensor(sensor_v)
        odom_rng = rng_stream(sim_v['seed'], ODOMETRY_STREAM)
        sensor_rng = rng_stream(sensor_v['seed'], SENSOR_STREAM)
        state = sim.start
        for k in range(steps):
            t_ns = codec.step_time_ns(k, sim.dt_s)
            sec, nsec = codec.ns_to_stamp(t_ns)
            if pub_clock is not None:  # the tick first: inputs ahead of it would be dropped
                pub_clock.publish(Clock(clock=rclpy.time.Time(nanoseconds=t_ns).to_msg()))
                assert _spin(ex, lambda: all(n.clock_ns == t_ns for n in nodes[:4]), 10.0)
            odo = measure_odometry(state, sim.odometry_noise, odom_rng)
            om = TwistStamped()
            om.header.stamp.sec, om.header.stamp.nanosec = sec, nsec
            om.header.frame_id = 'base_link'
            om.twist.linear.x, om.twist.angular.z = odo.speed_mps, odo.yaw_rate_radps
            psi = codec.yaw_through_quaternion(state.psi_rad)
            dm = PoseArray()
            dm.header = om.header
            for d in sensor.observe(state.x_m, state.y_m, psi, sensor_rng):
                p = Pose()
                p.position.x, p.position.y = codec.range_bearing_to_point(d.range_m, d.bearing_rad)
                p.orientation.w = 1.0
                dm.poses.append(p)
            pub_odom.publish(om)
            pub_det.publish(dm)
            assert _spin(ex, lambda: t_ns in thrust and t_ns in poses, 10.0), \
                f'no command for step {k}; dropped {[n.dropped for n in nodes[:4]]}'
            u_c, m_c = thrust[t_ns]
            row = ref[k]
            assert (u_c, m_c) == (row['u_c_n'], row['m_c_nm']), k
            assert poses[t_ns] == (row['x_est_m'], row['y_est_m']), k
            state = sim.dynamics.step(state, thrusts_from_force_moment(
                u_c_n=u_c, m_c_nm=m_c, half_gauge_b_m=sim.dynamics.rover.half_gauge_b_m), sim.dt_s)
        assert not any(v for n in nodes[:4] for v in n.dropped.values())
        if with_clock:
            last_ns = codec.step_time_ns(steps - 1, sim.dt_s)
            assert nodes[0].get_clock().now().nanoseconds == last_ns
        assert not math.isnan(u_c)
    finally:
        for n in nodes:
            n.destroy_node()
        rclpy.try_shutdown(context=ctx)
