"""Recorder throughput: the executor alone against the executor plus batched takes.

Not a test: prints numbers only. A publisher fills 13 topics (the graph's count) with
``--per-topic`` Clock messages each while the recorder does not spin (its queues hold them
all), then the recorder's node is spun until every message is written, either by
``spin_once`` alone (one message per call: how the recorder ran before) or by ``spin_once``
followed by ``Recorder.take_pending`` (how it runs now). Prints messages per second and the
ratio. A lockstep many-process paper run sends about 2000 recorded messages per second.

Run: ``source setup.bash && python bench/bench_recorder.py [--per-topic 900]``.
"""
from __future__ import annotations

import argparse
import sys
import tempfile
import time
import uuid
from pathlib import Path

from rclpy.executors import SingleThreadedExecutor
from rosgraph_msgs.msg import Clock

from rover_bag.recorder import Recorder, RecorderOptions

sys.path.insert(0, str(Path(__file__).resolve().parent.parent / 'test'))  # test/support
from support.bag_fixtures import ros_test_env  # noqa: E402

TOPICS = 13


def drain_rate(per_topic: int, batched: bool) -> float:
    """Messages per second the recorder writes from full queues."""
    with ros_test_env() as env, tempfile.TemporaryDirectory() as tmp:
        prefix = f'/b{uuid.uuid4().hex[:8]}'
        names = [f'{prefix}/t{i}' for i in range(TOPICS)]
        pub_node = env.node('bench_pub')
        pubs = [pub_node.create_publisher(Clock, n, per_topic) for n in names]
        rec = Recorder.create(Path(tmp) / 'b.mcap', {n: Clock for n in names},
                              context=env.context,
                              options=RecorderOptions(qos_depth=per_topic))
        executor = SingleThreadedExecutor(context=env.context)
        executor.add_node(rec.node)
        try:
            if not env.spin_until(lambda: all(p.get_subscription_count() for p in pubs), 10.0):
                raise RuntimeError('the recorder did not match the publishers')
            msg = Clock()
            for k in range(per_topic):
                msg.clock.sec = k
                for p in pubs:
                    p.publish(msg)
            total = per_topic * TOPICS
            t0 = time.perf_counter()
            deadline = t0 + 120.0
            while sum(rec.counts().values()) < total and time.perf_counter() < deadline:
                executor.spin_once(timeout_sec=0.05)
                if batched:
                    rec.take_pending()
            took = time.perf_counter() - t0
            written = sum(rec.counts().values())
        finally:
            executor.shutdown()
            rec.close()
        if written < total:
            raise RuntimeError(f'only {written} of {total} messages written')
        return total / took


def main() -> None:
    """Print both drain rates and their ratio."""
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument('--per-topic', type=int, default=900)
    args = ap.parse_args()
    alone = drain_rate(args.per_topic, batched=False)
    batched = drain_rate(args.per_topic, batched=True)
    print(f'{TOPICS} topics x {args.per_topic} messages')
    print(f'executor spin_once alone:      {alone:9.0f} messages/s')
    print(f'spin_once + take_pending:      {batched:9.0f} messages/s')
    print(f'ratio:                         {batched / alone:9.1f}x')


if __name__ == '__main__':
    main()
