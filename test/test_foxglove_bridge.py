"""Live view over the Foxglove WebSocket protocol, checked with a real WebSocket client.

The client (``websockets``) speaks the protocol foxglove-sdk serves (subprotocol
``foxglove.sdk.v1``): JSON ``serverInfo`` and ``advertise``, a JSON ``subscribe``, then binary
message frames: opcode 0x01, uint32 subscription id, uint64 log time, the CDR payload.
"""
from __future__ import annotations

import asyncio
import csv
import json
import os
import socket
import struct
import subprocess
import sys
import threading
import time
from pathlib import Path
from typing import Any

import pytest
import rclpy
from geometry_msgs.msg import PoseWithCovarianceStamped
from rclpy.context import Context
from rclpy.executors import SingleThreadedExecutor
from rclpy.serialization import deserialize_message, serialize_message

from rover_bag.schema import message_definition

websockets = pytest.importorskip('websockets')
pytest.importorskip('foxglove')

SUBPROTOCOL = 'foxglove.sdk.v1'
MESSAGE_DATA = 0x01


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(('127.0.0.1', 0))
        return int(s.getsockname()[1])


async def _connect(port: int, deadline_s: float) -> Any:
    end = time.monotonic() + deadline_s
    while True:
        try:
            return await websockets.connect(f'ws://127.0.0.1:{port}', subprotocols=[SUBPROTOCOL],
                                            max_size=None, open_timeout=2.0)
        except (OSError, websockets.exceptions.InvalidHandshake, asyncio.TimeoutError):
            if time.monotonic() > end:
                raise
            await asyncio.sleep(0.05)


async def _session(
    port: int,
    topic: str,
    *,
    want: int,
    connect_s: float,
    recv_s: float,
    wait_for_topics: frozenset[str] = frozenset(),
) -> tuple[dict[str, dict[str, Any]], list[bytes]]:
    """Collect what a Foxglove client receives.

    Connect, collect advertisements, subscribe to ``topic`` once advertised (and every
    topic of ``wait_for_topics`` is), return (channels by topic, CDR payloads received).
    """
    ws = await _connect(port, connect_s)
    channels: dict[str, dict[str, Any]] = {}
    payloads: list[bytes] = []
    sub_id = 42
    subscribed = False
    t0 = time.monotonic()
    log: list[str] = []
    try:
        info = json.loads(await asyncio.wait_for(ws.recv(), recv_s))
        assert info['op'] == 'serverInfo' and 'cdr' in info['supportedEncodings']
        while len(payloads) < want:
            try:
                frame = await asyncio.wait_for(ws.recv(), recv_s)
            except (websockets.exceptions.ConnectionClosed, asyncio.TimeoutError) as exc:
                log.append(f'{time.monotonic() - t0:.2f} {type(exc).__name__}')
                break
            if isinstance(frame, str):
                doc = json.loads(frame)
                log.append(
                    f'{time.monotonic() - t0:.2f} {doc["op"]} {len(doc.get("channels", []))} '
                    f'{doc.get("message", "")}'
                )
                if doc['op'] == 'advertise':
                    channels.update({c['topic']: c for c in doc['channels']})
                if doc['op'] == 'status' and 'Unknown channel' in doc.get('message', ''):
                    # foxglove-sdk can see a subscribe that follows an advertisement at once
                    # before it has the channel for this client: ask again a moment later
                    await asyncio.sleep(0.1)
                    subscribed = False
                ready = topic in channels and wait_for_topics <= set(channels)
                if ready and not subscribed:
                    await ws.send(json.dumps({'op': 'subscribe', 'subscriptions': [
                        {'id': sub_id, 'channelId': channels[topic]['id']}]}))
                    subscribed = True
                    log.append(f'{time.monotonic() - t0:.2f} subscribed')
                continue
            opcode, sid, _log_time = struct.unpack_from('<BIQ', frame)
            assert opcode == MESSAGE_DATA and sid == sub_id
            payloads.append(bytes(frame[13:]))
    finally:
        await ws.close()
    channels['_log'] = log  # type: ignore[assignment]
    return channels, payloads


def test_bridge_relays_the_published_cdr_bytes() -> None:
    """In-process: a publisher, the bridge, a client; every byte arrives as published."""
    from rover_bringup.foxglove_bridge import FoxgloveBridge
    ctx = Context()
    rclpy.init(context=ctx)
    pub_node = rclpy.create_node('fake_slam', context=ctx)
    pub = pub_node.create_publisher(PoseWithCovarianceStamped, '/slam/pose', 10)
    bridge_node = rclpy.create_node('foxglove_bridge_test', context=ctx)
    bridge = FoxgloveBridge(bridge_node, port=0, discovery_period_s=0.05)
    executor = SingleThreadedExecutor(context=ctx)
    executor.add_node(pub_node)
    executor.add_node(bridge_node)
    sent: list[bytes] = []
    stop = threading.Event()

    def spin() -> None:
        i = 0
        while not stop.is_set():
            executor.spin_once(timeout_sec=0.01)
            i += 1
            if i % 3 == 0:
                msg = PoseWithCovarianceStamped()
                msg.header.frame_id = 'map'
                msg.header.stamp.sec, msg.header.stamp.nanosec = i, 90_000_000
                msg.pose.pose.position.x, msg.pose.pose.position.y = 0.25 * i, -0.5 * i
                msg.pose.pose.orientation.w = 1.0
                msg.pose.covariance = [float(k) * 1e-4 for k in range(36)]
                sent.append(serialize_message(msg))
                pub.publish(msg)

    thread = threading.Thread(target=spin, daemon=True)
    thread.start()
    try:
        channels, payloads = asyncio.run(
            _session(bridge.port, '/slam/pose', want=20, connect_s=10.0, recv_s=10.0)
        )
    finally:
        stop.set()
        thread.join(timeout=5.0)
        bridge.close()
        executor.shutdown(timeout_sec=1.0)
        pub_node.destroy_node()
        bridge_node.destroy_node()
        rclpy.try_shutdown(context=ctx)
    channels.pop('_log')
    ch = channels['/slam/pose']
    assert ch['encoding'] == 'cdr' and ch['schemaEncoding'] == 'ros2msg'
    assert ch['schemaName'] == 'geometry_msgs/msg/PoseWithCovarianceStamped'
    assert ch['schema'] == message_definition('geometry_msgs/msg/PoseWithCovarianceStamped')
    assert len(payloads) == 20
    # raw relay: each payload is exactly the bytes of one publication, in order
    first = sent.index(payloads[0])
    assert payloads == sent[first:first + 20]
    msgs = [deserialize_message(p, PoseWithCovarianceStamped) for p in payloads]
    for m in msgs:
        i = m.header.stamp.sec
        assert (m.pose.pose.position.x, m.pose.pose.position.y) == (0.25 * i, -0.5 * i)
        assert list(m.pose.covariance) == [float(k) * 1e-4 for k in range(36)]


def test_bridge_refuses_a_busy_port() -> None:
    from rover_bringup.foxglove_bridge import BridgeError, FoxgloveBridge
    ctx = Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node('bridge_busy', context=ctx)
    first = FoxgloveBridge(node, port=0)
    try:
        with pytest.raises(BridgeError, match='cannot start'):
            FoxgloveBridge(node, port=first.port)
        with pytest.raises(BridgeError, match='0..65535'):
            FoxgloveBridge(node, port=70000)
    finally:
        first.close()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)


GRAPH = ('/clock', '/rover/ground_truth', '/rover/odometry', '/rover/landmark_detections',
         '/observer/disturbance', '/observer/rough_terrain', '/slam/pose', '/slam/landmarks',
         '/guidance/setpoint', '/guidance/velocity', '/control/thrust')
VIZ = ('/viz/map', '/viz/landmarks', '/viz/hazards', '/viz/path')


def test_launcher_live_view_and_recorded_scene(tmp_path: Path) -> None:
    """The launcher's live view serves every topic to a Foxglove client.

    `launcher --foxglove PORT --record DIR`: a client sees every graph and marker topic,
    the /slam/pose CDR it receives decodes to the poses the graph published (the monitor's
    trajectory rows and the recorded bytes), and the bag holds the same marker scenes.
    """
    from support.short_run import SHORT_SCENARIO
    scenario = tmp_path / 'short.yaml'
    scenario.write_text(SHORT_SCENARIO.replace('duration_s: 18.0', 'duration_s: 40.0'))
    port = _free_port()
    bag, traj = tmp_path / 'live', tmp_path / 'traj.csv'
    proc = subprocess.Popen(
        [
            sys.executable,
            '-m',
            'rover_bringup.launcher',
            '--scenario',
            str(scenario),
            '--quiet',
            '--record',
            str(bag),
            '--foxglove',
            str(port),
            '--trajectory',
            str(traj),
            '--wall-timeout',
            '120',
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        env=os.environ.copy(),
    )
    try:
        channels, payloads = asyncio.run(
            _session(
                port,
                '/slam/pose',
                want=10**6,
                connect_s=60.0,
                recv_s=20.0,
                wait_for_topics=frozenset(GRAPH),
            )
        )
        out, _ = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.wait()
    # the 40 s scenario ends on its duration: exit code 1 (launcher.EXIT_CODES)
    assert proc.returncode == 1, out.decode(errors='replace')[-3000:]
    log = channels.pop('_log')
    assert len(payloads) >= 10, (len(payloads), ' | '.join(log))
    for topic in GRAPH + VIZ:
        assert topic in channels, (topic, sorted(channels))
        assert (
            channels[topic]['encoding'] == 'cdr' and channels[topic]['schemaEncoding'] == 'ros2msg'
        )
        assert channels[topic]['schema'] == message_definition(channels[topic]['schemaName'])
    assert channels['/viz/path']['schemaName'] == 'visualization_msgs/msg/MarkerArray'
    assert len(payloads) >= 10, (len(payloads), channels['_log'])
    print(f'client received {len(payloads)} /slam/pose messages of 445')
    rows = {float(r['t_s']): r for r in csv.DictReader(traj.open())}
    from rover_bag.reader import BagReader
    with BagReader(bag) as reader:
        recorded = {}
        for m in reader.messages(['/slam/pose']):
            msg = deserialize_message(m.data, PoseWithCovarianceStamped)
            recorded[(msg.header.stamp.sec, msg.header.stamp.nanosec)] = m.data
    stamps = []
    for data in payloads:
        msg = deserialize_message(data, PoseWithCovarianceStamped)
        st = msg.header.stamp
        stamps.append(st.sec * 10**9 + st.nanosec)
        assert recorded[(st.sec, st.nanosec)] == data  # the same bytes the recorder stored
        row = rows[(st.sec * 10**9 + st.nanosec) * 1e-9]
        assert msg.pose.pose.position.x == float(row['x_est_m'])
        assert msg.pose.pose.position.y == float(row['y_est_m'])
        assert msg.header.frame_id == 'map'
    assert stamps == sorted(stamps) and len(set(stamps)) == len(stamps)
    # the side outputs (markers, bridge, recorder) leave the lockstep graph bit-identical to
    # the headless runner, as test_graph checks without them
    from rover_bringup.config import default_config_path, resolve_all
    from rover_bringup.runner import run
    ref = run(resolve_all(default_config_path('params.yaml'), scenario)).rows
    assert len(ref) == len(rows) == 445
    for r in ref:
        got = rows[r['t_s']]
        assert all(
            float(got[k]) == r[k]
            for k in ('x_m', 'y_m', 'x_est_m', 'y_est_m', 'z_t1_hat', 'u_c_n')
        ), r['t_s']
    # the bag holds the scenes too (read with rosbags, as Foxglove or rosbag2 would)
    rosbags = pytest.importorskip('rosbags')  # noqa: F841
    from rosbags.rosbag2 import Reader
    from rosbags.typesys import Stores, get_typestore
    store = get_typestore(Stores.ROS2_JAZZY)
    last: dict[str, Any] = {}
    counts: dict[str, int] = {}
    with Reader(bag) as r:
        for c, _t, raw in r.messages():
            if c.topic in VIZ:
                last[c.topic] = store.deserialize_cdr(raw, c.msgtype)
                counts[c.topic] = counts.get(c.topic, 0) + 1
    # one scene at the first step at or after each whole second (ours): n = 0..39 s (the last
    # step is 39.96 s, 444 x 0.09 s) -> 40 scenes
    assert counts == {t: 40 for t in VIZ}
    ns = [m.ns for m in last['/viz/landmarks'].markers]
    # 3 landmarks mapped, each with its ellipse: the marker node's EKF copy agreed with /slam/pose
    assert ns.count('landmarks/estimate') == 3 and ns.count('landmarks/covariance') == 3
    hazards = [m for m in last['/viz/hazards'].markers if m.ns == 'hazards/detected']
    assert len(hazards) == 1  # one detection episode in this scenario
    path = next(m for m in last['/viz/path'].markers if m.ns == 'path/slam')
    last_scene = min(t for t in rows if t >= 39.0)  # the path as drawn at the last scene
    assert abs(path.points[0].x - 1.0) < 0.05 and abs(path.points[0].y - 3.0) < 0.05  # the start
    assert abs(path.points[-1].x - float(rows[last_scene]['x_est_m'])) < 0.06


def test_standalone_bridge_node_across_processes() -> None:
    """The bridge runs as a node of its own.

    `ros2 run rover_bringup foxglove_bridge` (here `python -m`): a publisher in this process,
    the bridge in its own, a client: the CDR decodes to the published values.
    """
    port = _free_port()
    bridge = subprocess.Popen(
        [
            sys.executable,
            '-m',
            'rover_bringup.foxglove_bridge',
            '--ros-args',
            '-p',
            f'port:={port}',
            '-p',
            'topics:=/slam/pose',
        ],
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        env=os.environ.copy(),
    )
    ctx = Context()
    rclpy.init(context=ctx)
    node = rclpy.create_node('fake_slam_2', context=ctx)
    pub = node.create_publisher(PoseWithCovarianceStamped, '/slam/pose', 10)
    stop = threading.Event()

    def publish() -> None:
        i = 0
        while not stop.is_set():
            i += 1
            msg = PoseWithCovarianceStamped()
            msg.header.frame_id = 'map'
            msg.header.stamp.sec = i
            msg.pose.pose.position.x, msg.pose.pose.position.y = 0.125 * i, 2.0
            msg.pose.pose.orientation.w = 1.0
            pub.publish(msg)
            time.sleep(0.02)

    thread = threading.Thread(target=publish, daemon=True)
    thread.start()
    try:
        channels, payloads = asyncio.run(
            _session(port, '/slam/pose', want=5, connect_s=60.0, recv_s=30.0)
        )
    finally:
        stop.set()
        thread.join(timeout=5.0)
        bridge.send_signal(2)
        try:
            out, _ = bridge.communicate(timeout=10)
        except subprocess.TimeoutExpired:
            bridge.kill()
            out, _ = bridge.communicate()
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
    channels.pop('_log')
    assert set(channels) == {'/slam/pose'}  # only the topics asked for
    assert len(payloads) == 5
    for data in payloads:
        m = deserialize_message(data, PoseWithCovarianceStamped)
        assert (m.pose.pose.position.x, m.pose.pose.position.y) == (
            0.125 * m.header.stamp.sec,
            2.0,
        )
    assert bridge.returncode == 0, out.decode(errors='replace')
