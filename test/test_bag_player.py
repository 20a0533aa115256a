"""Playback through DDS: timing scaled by rate (steady clock), topic filter, /clock, offset.

The schedule is checked on a stand-in steady clock (the player's ``time.sleep`` advances its
``time.monotonic`` at once), so it is exact under any load; what it takes on the real clock is
printed by ``bench/bench_player.py``.
"""

from __future__ import annotations

import threading
import time
import uuid
from pathlib import Path
from typing import Callable, Iterator

import pytest
import rclpy
from rclpy.publisher import Publisher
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


class _SteadyClock:
    """Stands in for the player module's ``time``: ``sleep`` advances ``monotonic`` at once.

    Also notes (topic, time) of every publish and every sleep asked for.
    """

    def __init__(self) -> None:
        self.now = 1000.0
        self.sleeps: list[float] = []
        self.published: list[tuple[str, float]] = []

    def monotonic(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        self.sleeps.append(seconds)
        self.now += seconds

    @classmethod
    def install(cls, monkeypatch: pytest.MonkeyPatch) -> _SteadyClock:
        clock = cls()
        monkeypatch.setattr(f'{Player.__module__}.time', clock)
        publish = Publisher.publish

        def noted(pub: Publisher, msg: object) -> None:
            clock.published.append((pub.topic_name, clock.now))
            publish(pub, msg)
        monkeypatch.setattr(Publisher, 'publish', noted)
        return clock


def _play_while_spinning(env: RosTestEnv, player: Player, received: Callable[[], bool],
                         timeout_s: float = 10.0) -> PlayStats:
    """Play in a thread while spinning, then spin until what was played is ``received``."""
    result: list[PlayStats] = []
    thread = threading.Thread(target=lambda: result.append(player.play()), daemon=True)
    thread.start()
    assert env.spin_until(lambda: not thread.is_alive(), timeout_s)
    assert env.spin_until(received, timeout_s)  # the messages in flight
    return result[0]


def test_rate_scales_recorded_timing(env: RosTestEnv, tmp_path: Path,
                                     monkeypatch: pytest.MonkeyPatch) -> None:
    topic = f'/p{uuid.uuid4().hex[:8]}/a'
    sink = _Sink(env, [topic])
    player = Player.create(_bag(tmp_path, [topic]), context=env.context,
                           options=PlayOptions(rate=4.0, wait_for_subscribers_s=10.0))
    try:
        assert player.wait_for_subscribers(10.0)  # on the real clock
        clock = _SteadyClock.install(monkeypatch)
        stats = _play_while_spinning(env, player, lambda: len(sink.got[topic]) >= 11)
    finally:
        player.close()
    assert [v for _, v in sink.got[topic]] == list(range(11))
    # message i of 11 over 1.0 s, at rate 4: due i * 0.1 s / 4 after the start
    t0 = clock.published[0][1]
    assert [n for n, _ in clock.published] == [topic] * 11
    assert [t - t0 for _, t in clock.published] == pytest.approx([i * 0.025 for i in range(11)])
    assert stats.published == {topic: 11} and not stats.stopped
    assert stats.wall_s == pytest.approx(0.25)  # the player's own steady-clock span
    assert max(clock.sleeps) <= 0.05  # waits sliced: stop and Ctrl-C are seen within 50 ms


def test_topic_filter_start_offset_and_synthesised_clock(env: RosTestEnv, tmp_path: Path,
                                                         monkeypatch: pytest.MonkeyPatch) -> None:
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
        assert player.wait_for_subscribers(10.0)  # on the real clock
        clock = _SteadyClock.install(monkeypatch)
        stats = _play_while_spinning(env, player,
                                     lambda: len(sink.got[a]) >= 6 and len(clocks) >= 5)
    finally:
        player.close()
    assert [v for _, v in sink.got[a]] == [5, 6, 7, 8, 9, 10]  # log time >= start + 0.5 s
    assert sink.got[b] == []
    # /clock at 50 Hz of playback time (0.02 s = 0.04 s of log time at rate 2) until the last
    # message is due (0.5 s of log = 0.25 s): ticks 0, 0.02, ..., 0.24
    clock_times = [t for n, t in clock.published if n != a]
    assert stats.clock_published == len(clock_times) == 13
    ticks = [t - clock_times[0] for t in clock_times]
    assert ticks == pytest.approx([k * 0.02 for k in range(13)])
    assert len(clocks) >= 5 and clocks == sorted(clocks)
    assert clocks[0] >= START_NS + SPAN_NS // 2 and clocks[-1] <= START_NS + SPAN_NS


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
        player.stop()
        # a hang guard: how soon it stops is bench/bench_player.py's (the 50 ms slices above)
        assert env.spin_until(lambda: not thread.is_alive(), 10.0)
    finally:
        player.close()
    assert result[0].stopped and result[0].loops >= 2
