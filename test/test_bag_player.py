"""Playback through DDS: timing scaled by rate (steady clock), topic filter, /clock, offset."""

from __future__ import annotations

import threading
import time
import uuid
from pathlib import Path
from typing import Iterator

import pytest
import rclpy
from rclpy.serialization import serialize_message
from rosgraph_msgs.msg import Clock
from std_msgs.msg import Int32

from rover_bag.player import PlayOptions, Player, PlayStats
from rover_bag.qos import QosProfile
from support.bag_fixtures import RosTestEnv, ros_test_env
from rover_bag.writer import BagWriter, TopicInfo

START_NS = 1_700_000_000_000_000_000
SPAN_NS = 1_000_000_000


@pytest.fixture
def env() -> Iterator[RosTestEnv]:
    with ros_test_env() as e:
        yield e


def _bag(tmp_path: Path, topics: list[str], n: int = 11) -> Path:
    """N messages per topic, evenly spread over exactly SPAN_NS; data = index."""
    path = tmp_path / f'{uuid.uuid4().hex[:6]}.mcap'
    with BagWriter(path) as writer:
        for t in topics:
            writer.add_topic(TopicInfo(name=t, type='std_msgs/msg/Int32',
                                       offered_qos_profiles=(QosProfile(history='unknown'),)))
        for i in range(n):
            for t in topics:
                writer.write(t, serialize_message(Int32(data=i)),
                             log_time_ns=START_NS + i * SPAN_NS // (n - 1))
    return path


class _Sink:
    def __init__(self, env: RosTestEnv, topics: list[str]) -> None:
        self.node = env.node(f'sink_{uuid.uuid4().hex[:6]}')
        self.got: dict[str, list[tuple[float, int]]] = {t: [] for t in topics}
        for t in topics:
            self.node.create_subscription(
                Int32, t, lambda m, t=t: self.got[t].append((time.monotonic(), m.data)), 20)


def _play_while_spinning(env: RosTestEnv, player: Player, timeout_s: float = 10.0) -> PlayStats:
    result: list[PlayStats] = []
    thread = threading.Thread(target=lambda: result.append(player.play()), daemon=True)
    thread.start()
    assert env.spin_until(lambda: not thread.is_alive(), timeout_s)
    env.spin_for(0.2)  # bounded drain of in-flight messages
    return result[0]


def test_rate_scales_recorded_timing(env: RosTestEnv, tmp_path: Path) -> None:
    topic = f'/p{uuid.uuid4().hex[:8]}/a'
    sink = _Sink(env, [topic])
    player = Player.create(_bag(tmp_path, [topic]), context=env.context,
                           options=PlayOptions(rate=4.0, wait_for_subscribers_s=10.0))
    try:
        stats = _play_while_spinning(env, player)
    finally:
        player.close()
    got = sink.got[topic]
    assert [v for _, v in got] == list(range(11))
    span = got[-1][0] - got[0][0]
    assert 0.2 <= span <= 0.6, span  # 1.0 s recorded / rate 4 = 0.25 s
    assert stats.published == {topic: 11} and not stats.stopped
    assert 0.24 <= stats.wall_s <= 0.6, stats.wall_s  # player's own steady-clock span


def test_topic_filter_start_offset_and_synthesised_clock(env: RosTestEnv, tmp_path: Path) -> None:
    prefix = f'/p{uuid.uuid4().hex[:8]}'
    a, b = f'{prefix}/a', f'{prefix}/b'
    sink = _Sink(env, [a, b])
    clocks: list[int] = []
    sink.node.create_subscription(  # /clock remapped: no cross-talk with concurrent runs
        Clock, f'{prefix}/clock',
        lambda m: clocks.append(m.clock.sec * 1_000_000_000 + m.clock.nanosec), 50)
    options = PlayOptions(rate=2.0, topics=(a,), start_offset_s=0.5, clock_hz=50.0,
                          wait_for_subscribers_s=10.0)
    node = rclpy.create_node('bag_test_player', context=env.context,
                             cli_args=['--ros-args', '-r', f'/clock:={prefix}/clock'])
    env.nodes.append(node)
    player = Player(node, _bag(tmp_path, [a, b]), options=options)
    try:
        assert player.topics == (a,)
        stats = _play_while_spinning(env, player)
    finally:
        player.close()
    assert [v for _, v in sink.got[a]] == [5, 6, 7, 8, 9, 10]  # log time >= start + 0.5 s
    assert sink.got[b] == []
    assert stats.clock_published >= 5 and len(clocks) >= 5
    assert clocks == sorted(clocks)
    assert START_NS + SPAN_NS // 2 <= clocks[0] and clocks[-1] <= START_NS + SPAN_NS + 50_000_000


def test_stop_ends_looping_playback_promptly(env: RosTestEnv, tmp_path: Path) -> None:
    topic = f'/p{uuid.uuid4().hex[:8]}/loop'
    sink = _Sink(env, [topic])
    player = Player.create(_bag(tmp_path, [topic], n=3), context=env.context,
                           options=PlayOptions(rate=10.0, loop=True, wait_for_subscribers_s=10.0))
    result: list[PlayStats] = []
    thread = threading.Thread(target=lambda: result.append(player.play()), daemon=True)
    thread.start()
    try:
        assert env.spin_until(lambda: len(sink.got[topic]) >= 7, 10.0)  # > 2 loops of 3
        t0 = time.monotonic()
        player.stop()
        assert env.spin_until(lambda: not thread.is_alive(), 2.0)
        assert time.monotonic() - t0 < 0.5
    finally:
        player.close()
    assert result[0].stopped and result[0].loops >= 2
