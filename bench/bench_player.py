"""Player timing on the real steady clock: rate scaling and how soon stop() ends a loop.

Not a test: prints numbers only (test/test_bag_player.py checks the schedule exactly on a
stand-in clock, so no test depends on the machine's load). A bag of 11 Int32 messages over
1.0 s is played at ``--rate`` to a subscriber in the same process; printed are the player's own
span (``PlayStats.wall_s``) and the span between the first and last message received, each as
a ratio to the ideal 1.0 s / rate, then the time from ``Player.stop()`` to the end of a looping
playback (the player sleeps in slices of at most 50 ms).

Run: ``source setup.bash && python bench/bench_player.py [--rate 4] [--repeat 5]``.
"""
from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import threading
import time
import uuid
from pathlib import Path

from rclpy.serialization import serialize_message
from std_msgs.msg import Int32

from rover_bag.player import PlayOptions, Player, PlayStats
from rover_bag.qos import QosProfile
from rover_bag.writer import BagWriter, TopicInfo

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / 'test'))  # test/support
from support.bag_fixtures import RosTestEnv, ros_test_env  # noqa: E402

START_NS = 1_700_000_000_000_000_000
SPAN_NS = 1_000_000_000


def _bag(path: Path, topic: str, n: int) -> Path:
    """Write ``n`` Int32 messages (data = index) spread evenly over exactly SPAN_NS."""
    with BagWriter(path) as writer:
        writer.add_topic(TopicInfo(name=topic, type='std_msgs/msg/Int32',
                                   offered_qos_profiles=(QosProfile(history='unknown'),)))
        for i in range(n):
            writer.write(topic, serialize_message(Int32(data=i)),
                         log_time_ns=START_NS + i * SPAN_NS // (n - 1))
    return path


def _received(env: RosTestEnv, topic: str) -> list[float]:
    """Subscribe to ``topic``; return the list the receive times are appended to."""
    got: list[float] = []
    env.node(f'sink_{uuid.uuid4().hex[:6]}').create_subscription(
        Int32, topic, lambda _m: got.append(time.monotonic()), 100)
    return got


def _play(env: RosTestEnv, player: Player) -> PlayStats:
    result: list[PlayStats] = []
    thread = threading.Thread(target=lambda: result.append(player.play()), daemon=True)
    thread.start()
    if not env.spin_until(lambda: not thread.is_alive(), 60.0):
        raise RuntimeError('playback did not end within 60 s')
    return result[0]


def rate_spans(tmp: Path, rate: float) -> tuple[float, float]:
    """Return (player span, received span) of one playback at ``rate``, in seconds."""
    with ros_test_env() as env:
        topic = f'/p{uuid.uuid4().hex[:8]}/a'
        got = _received(env, topic)
        player = Player.create(_bag(tmp / f'{uuid.uuid4().hex[:6]}.mcap', topic, 11),
                               context=env.context,
                               options=PlayOptions(rate=rate, wait_for_subscribers_s=10.0))
        try:
            stats = _play(env, player)
            env.spin_until(lambda: len(got) >= 11, 10.0)
        finally:
            player.close()
        if len(got) < 11:
            raise RuntimeError(f'received {len(got)} of 11 messages')
        return stats.wall_s, got[-1] - got[0]


def stop_latency(tmp: Path) -> float:
    """Seconds from ``stop()`` to the end of a looping playback (rate 10, 3 messages)."""
    with ros_test_env() as env:
        topic = f'/p{uuid.uuid4().hex[:8]}/loop'
        got = _received(env, topic)
        player = Player.create(_bag(tmp / f'{uuid.uuid4().hex[:6]}.mcap', topic, 3),
                               context=env.context,
                               options=PlayOptions(rate=10.0, loop=True,
                                                   wait_for_subscribers_s=10.0))
        thread = threading.Thread(target=player.play, daemon=True)
        thread.start()
        try:
            if not env.spin_until(lambda: len(got) >= 7, 30.0):
                raise RuntimeError('the loop did not play twice within 30 s')
            t0 = time.monotonic()
            player.stop()
            thread.join(timeout=30.0)
            return time.monotonic() - t0
        finally:
            player.close()


def main() -> None:
    """Print the rate ratios and the stop latency (median and worst of ``--repeat``)."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--rate', type=float, default=4.0)
    ap.add_argument('--repeat', type=int, default=5)
    args = ap.parse_args()
    ideal = SPAN_NS * 1e-9 / args.rate
    with tempfile.TemporaryDirectory() as d:
        tmp = Path(d)
        spans = [rate_spans(tmp, args.rate) for _ in range(args.repeat)]
        stops = [stop_latency(tmp) for _ in range(args.repeat)]
    own = [s for s, _ in spans]
    recv = [r for _, r in spans]
    print(f'1.0 s of bag at rate {args.rate:g}: ideal {ideal:.3f} s, {args.repeat} runs')
    print(f'player span / ideal:    median {statistics.median(own) / ideal:6.3f}  '
          f'worst {max(own) / ideal:6.3f}')
    print(f'received span / ideal:  median {statistics.median(recv) / ideal:6.3f}  '
          f'worst {max(recv) / ideal:6.3f}')
    print(f'stop() to end of loop:  median {statistics.median(stops) * 1e3:6.1f} ms  '
          f'worst {max(stops) * 1e3:6.1f} ms')


if __name__ == '__main__':
    main()
