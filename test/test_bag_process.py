"""The record/play CLIs as processes.

Signals finalise the bag, SIGKILL loses only the open chunk.
"""

from __future__ import annotations

import signal
import subprocess
import sys
import time
import uuid
from pathlib import Path
from typing import Callable, Iterator

import pytest
from geometry_msgs.msg import PoseStamped
from mcap.reader import make_reader
from mcap_ros2.decoder import DecoderFactory
from rclpy.serialization import serialize_message
from std_msgs.msg import Int32

from rover_bag.reader import BagError, BagReader, decode
from support.bag_fixtures import RosTestEnv, ros_test_env
from rover_bag.writer import BagWriter, TopicInfo

# A hang guard, not a timing claim: it covers a fresh rclpy process starting and discovering
# on a loaded machine (20 s was too little next to a second pytest-xdist worker there).
UP_TIMEOUT_S = 120.0


@pytest.fixture
def env() -> Iterator[RosTestEnv]:
    with ros_test_env() as e:
        yield e


def _start_recorder(path: Path, topic: str) -> subprocess.Popen[str]:
    # os.environ carries the test's ROS_DOMAIN_ID / LOCALHOST discovery (set by ros_test_env)
    return subprocess.Popen(
        [sys.executable, '-m', 'rover_bringup.recorder_node', '--output', str(path),
         '--topics', topic, '--chunk-size', '1024', '--flush-interval', '0.2',
         '--discovery-period', '0.1', '--ros-args', '-r', '__node:=bag_test_recorder'],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)


def _recovered_count(path: Path) -> int:
    try:
        with BagReader(path, recover=True) as reader:
            return reader.info.message_count
    except BagError:  # not even the header is on disk yet
        return 0


def _publish_until(env: RosTestEnv, topic: str, condition: Callable[[], bool],
                   timeout_s: float) -> int:
    node = env.node(f'pub_{uuid.uuid4().hex[:6]}')
    pub = node.create_publisher(PoseStamped, topic, 10)
    sent = 0
    deadline = time.monotonic() + timeout_s
    next_check = 0.0
    while time.monotonic() < deadline:
        msg = PoseStamped()
        msg.header.frame_id = str(sent)
        msg.pose.position.x = float(sent)
        pub.publish(msg)
        sent += 1
        env.executor.spin_once(timeout_sec=0.005)
        if time.monotonic() >= next_check:
            next_check = time.monotonic() + 0.1
            if condition():
                return sent
    raise AssertionError(f'condition not met within {timeout_s} s ({sent} sent)')


def test_sigkill_leaves_a_readable_file_up_to_the_last_chunk(env: RosTestEnv,
                                                              tmp_path: Path) -> None:
    topic = f'/k{uuid.uuid4().hex[:8]}/pose'
    path = tmp_path / 'killed.mcap'
    proc = _start_recorder(path, topic)
    try:
        _publish_until(env, topic, lambda: _recovered_count(path) >= 50, UP_TIMEOUT_S)
    finally:
        proc.send_signal(signal.SIGKILL)
        proc.communicate(timeout=10)
    assert proc.returncode == -signal.SIGKILL
    with pytest.raises(BagError, match='recover'):
        BagReader(path)
    with BagReader(path, recover=True) as reader:
        info = reader.info
        assert info.recovered and info.message_count >= 50
        assert info.topic(topic).type == 'geometry_msgs/msg/PoseStamped'
        poses = [decode(m) for m in reader.messages()]
    seq = [int(p.header.frame_id) for p in poses]
    assert seq == list(range(seq[0], seq[0] + len(seq)))  # a gap-free prefix of what was sent
    assert [p.pose.position.x for p in poses] == [float(s) for s in seq]


@pytest.mark.parametrize('sig', [signal.SIGINT, signal.SIGTERM])
def test_signal_finalises_the_bag(env: RosTestEnv, tmp_path: Path, sig: signal.Signals) -> None:
    topic = f'/s{uuid.uuid4().hex[:8]}/pose'
    path = tmp_path / 'stopped.mcap'
    proc = _start_recorder(path, topic)
    try:
        _publish_until(env, topic, lambda: _recovered_count(path) >= 20, UP_TIMEOUT_S)
        proc.send_signal(sig)
        _, err = proc.communicate(timeout=10)
    finally:
        if proc.poll() is None:
            proc.kill()
            proc.communicate()
    assert proc.returncode == 0, err
    assert 'Traceback' not in err
    with open(path, 'rb') as f:  # complete file: summary, statistics, rosbag2 record
        reader = make_reader(f, decoder_factories=[DecoderFactory()])
        summary = reader.get_summary()
        assert summary is not None and summary.statistics.message_count >= 20
        assert [m.name for m in reader.iter_metadata()] == ['rosbag2']
        f.seek(0)
        xs = [d.pose.position.x for _, _, _, d in reader.iter_decoded_messages()]
    assert len(xs) == summary.statistics.message_count and xs == sorted(xs)
    assert f'wrote {len(xs)} messages on 1 topics' in err


def test_play_cli_publishes_the_bag(env: RosTestEnv, tmp_path: Path) -> None:
    topic = f'/c{uuid.uuid4().hex[:8]}/n'
    path = tmp_path / 'cli.mcap'
    with BagWriter(path) as writer:
        writer.add_topic(TopicInfo(name=topic, type='std_msgs/msg/Int32'))
        for i in range(5):
            writer.write(topic, serialize_message(Int32(data=i)), log_time_ns=10**9 + i * 10**8)
    got: list[int] = []
    node = env.node('cli_sink')
    node.create_subscription(Int32, topic, lambda m: got.append(m.data), 10)
    proc = subprocess.Popen(
        [sys.executable, '-m', 'rover_bringup.player', str(path), '--rate', '2',
         '--wait-for-subscribers', '10'],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True)
    try:
        assert env.spin_until(lambda: len(got) == 5 and proc.poll() is not None, UP_TIMEOUT_S), got
    finally:
        if proc.poll() is None:
            proc.kill()
        _, err = proc.communicate(timeout=10)
    assert got == [0, 1, 2, 3, 4]
    assert proc.returncode == 0 and 'published 5 messages' in err
