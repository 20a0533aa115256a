"""Issue 16, item 3: causal log times, the player's tie rule and the reordering window.

* rover_bag's recorder, ``log_time='stamp'``: each message at its own stamp, monotone per
  bag (a late or unstamped message at the newest time, an absurd stamp not trusted), the
  stamp read from the CDR bytes;
* the player plays the clock topic first at equal log times;
* dac_observer's sequencer waits for the command of step k-1 while at most
  ``reorder_window_steps`` odometries wait beyond odometry(k), and a late command then
  gives exactly the in-order outputs; the synchronisers of the other nodes take any
  reordering between topics within their queue.
"""
from __future__ import annotations

import uuid
from pathlib import Path
from typing import Iterator

import pytest
from geometry_msgs.msg import TwistStamped
from rosgraph_msgs.msg import Clock
from std_msgs.msg import String

from rover_bag import BagMessage, BagReader
from rover_bag.player import clock_first
from rover_bag.recorder import Recorder, RecorderError, RecorderOptions, stamp_ns_of
from rover_bag.record_cli import _parser as record_parser
from rover_common.messages import Odometry, Thrust
from rover_common.sync import ExactTimeSynchronizer
from rover_observer.settings import REORDER_WINDOW_STEPS, ObserverError, build_observer
from rover_observer.settings import default_values as observer_defaults
from rover_observer.stepper import ObserverSequencer, ObserverStepper
from support.bag_fixtures import RosTestEnv, ros_test_env

DT = 90_000_000  # one step [ns]
S = 1_000_000_000


# -- the stamp in the CDR bytes -------------------------------------------------------------

def test_stamp_of_cdr_bytes() -> None:
    little = bytes([0, 1, 0, 0]) + (3).to_bytes(4, 'little') + (9).to_bytes(4, 'little')
    big = bytes([0, 0, 0, 0]) + (3).to_bytes(4, 'big') + (9).to_bytes(4, 'big')
    assert stamp_ns_of(little) == stamp_ns_of(big) == 3 * S + 9
    assert stamp_ns_of(little[:11]) is None                       # too short
    assert stamp_ns_of(bytes([0, 1, 0, 0]) + bytes(8)) is None    # zero: no stamp
    assert stamp_ns_of(bytes([0, 1, 0, 0]) + (1).to_bytes(4, 'little')
                       + (10**9).to_bytes(4, 'little')) is None   # nanosec >= 1e9
    assert stamp_ns_of(bytes([0, 1, 0, 0]) + (-1).to_bytes(4, 'little', signed=True)
                       + bytes(4)) is None                        # negative


def test_log_time_option_is_checked() -> None:
    assert RecorderOptions().log_time == 'receive'  # rosbag2's, by default
    with pytest.raises(RecorderError, match='log_time must be one of receive, stamp'):
        RecorderOptions(log_time='header')
    with pytest.raises(RecorderError, match='stamp_jump_limit_s'):
        RecorderOptions(log_time='stamp', stamp_jump_limit_s=0.0)
    args = record_parser().parse_args(['-o', 'x.mcap', '--all', '--log-time', 'stamp'])
    assert args.log_time == 'stamp'


# -- the recorder's 'stamp' policy through DDS ----------------------------------------------

@pytest.fixture
def env() -> Iterator[RosTestEnv]:
    with ros_test_env() as e:
        yield e


def _twist(t_ns: int) -> TwistStamped:
    msg = TwistStamped()
    msg.header.stamp.sec, msg.header.stamp.nanosec = divmod(t_ns, S)
    return msg


def _clock(t_ns: int) -> Clock:
    msg = Clock()
    msg.clock.sec, msg.clock.nanosec = divmod(t_ns, S)
    return msg


def test_stamp_policy_logs_each_message_at_its_stamp_monotone(env: RosTestEnv,
                                                             tmp_path: Path) -> None:
    prefix = f'/t{uuid.uuid4().hex[:8]}'
    topics = {f'{prefix}/clock': Clock, f'{prefix}/odom': TwistStamped,
              f'{prefix}/text': String}
    node = env.node('causal_pub')
    pubs = {t: node.create_publisher(typ, t, 10) for t, typ in topics.items()}
    path = tmp_path / 'stamp.mcap'
    rec = Recorder.create(path, topics, context=env.context,
                          options=RecorderOptions(log_time='stamp'))
    env.executor.add_node(rec.node)
    clock, odom, text = topics
    # (topic, message, expected log time): one at a time, so the reception order is this one
    sequence = [
        (clock, _clock(5 * S), 5 * S),
        (odom, _twist(5 * S), 5 * S),                    # its stamp
        (clock, _clock(5 * S + DT), 5 * S + DT),
        (odom, _twist(5 * S), 5 * S + DT),               # late: the newest time
        (text, String(data='no stamp'), 5 * S + DT),     # unstamped: the newest time
        (odom, _twist(5 * S + 2 * DT), 5 * S + 2 * DT),
        (odom, _twist(5 * S + 2 * DT + 61 * S), 5 * S + 2 * DT),  # > 60 s ahead: not used
        (odom, _twist(0), 5 * S + 2 * DT),               # zero stamp: the newest time
        (clock, _clock(6 * S), 6 * S),
    ]
    try:
        assert env.spin_until(lambda: all(p.get_subscription_count() > 0
                                          for p in pubs.values()), 10.0)
        for n, (topic, msg, _) in enumerate(sequence, start=1):
            pubs[topic].publish(msg)
            assert env.spin_until(lambda n=n: sum(rec.counts().values()) == n, 10.0)
    finally:
        rec.close()
    with BagReader(path, recover=True) as bag:  # file order
        got = [(m.topic, m.log_time_ns) for m in bag.messages()]
    assert got == [(topic, t) for topic, _, t in sequence]


def test_recorder_merges_what_the_executor_took_with_the_queues(env: RosTestEnv,
                                                               tmp_path: Path) -> None:
    """After take_pending(), a message the executor takes first is written in reception order.

    The executor picks a ready subscription by creation order: topic a's message, received
    after topic b's, would otherwise be written before it.
    """
    from rclpy.executors import SingleThreadedExecutor
    prefix = f'/t{uuid.uuid4().hex[:8]}'
    a, b = f'{prefix}/a', f'{prefix}/b'
    node = env.node('order_pub')
    pubs = {t: node.create_publisher(String, t, 10) for t in (a, b)}
    seen: list[str] = []
    probe = env.node('order_probe')
    for t in (a, b):
        probe.create_subscription(String, t, lambda m: seen.append(m.data), 10)
    path = tmp_path / 'order.mcap'
    rec = Recorder.create(path, {a: String, b: String}, context=env.context)  # a first
    executor = SingleThreadedExecutor(context=env.context)
    executor.add_node(rec.node)
    try:
        assert env.spin_until(lambda: all(p.get_subscription_count() == 2
                                          for p in pubs.values()), 10.0)
        rec.take_pending()  # from now on the spinning thread merges (spin_in_background)
        pubs[b].publish(String(data='first'))
        pubs[a].publish(String(data='second'))
        assert env.spin_until(lambda: len(seen) == 2, 10.0)
        for _ in range(20):  # the executor hands over a's message (or the discovery timer)
            executor.spin_once(timeout_sec=0.5)
            if rec._held:
                break
        rec.take_pending()
        assert rec.counts() == {a: 1, b: 1}
    finally:
        rec.close()
        executor.shutdown()
    with BagReader(path, recover=True) as bag:
        assert [m.topic for m in bag.messages()] == [b, a]


# -- the player's tie rule --------------------------------------------------------------------

def _m(topic: str, t_ns: int) -> BagMessage:
    return BagMessage(topic=topic, type='x/msg/Y', log_time_ns=t_ns, publish_time_ns=t_ns,
                      data=b'')


def test_player_plays_the_clock_first_at_equal_log_times() -> None:
    bag = [_m('/odom', 1), _m('/det', 1), _m('/clock', 1), _m('/odom', 2), _m('/clock', 2),
           _m('/clock', 3), _m('/odom', 4)]
    order = [(m.topic, m.log_time_ns) for m in clock_first(bag, '/clock')]
    assert order == [('/clock', 1), ('/odom', 1), ('/det', 1), ('/clock', 2), ('/odom', 2),
                     ('/clock', 3), ('/odom', 4)]
    # a bound on what one log time holds back; beyond, the messages go out as they come
    capped = [m.topic for m in clock_first([_m('/a', 1), _m('/b', 1), _m('/clock', 1)],
                                           '/clock', limit=1)]
    assert capped == ['/a', '/clock', '/b']


# -- dac_observer: the reordering window ------------------------------------------------------

def _sequencer(window: int = REORDER_WINDOW_STEPS) -> ObserverSequencer:
    return ObserverSequencer(ObserverStepper(observer_defaults()), window)


def _inputs(n: int) -> tuple[list[Odometry], list[Thrust]]:
    odometry = [Odometry(0.01 * k, 0.002 * (k % 7)) for k in range(n)]
    thrust = [Thrust(0.05 + 0.001 * k, -0.0005 * k) for k in range(n)]
    return odometry, thrust


def _in_order(n: int) -> list[tuple[int, object]]:
    seq = _sequencer()
    odometry, thrust = _inputs(n)
    out: list[tuple[int, object]] = []
    for k in range(n):
        out += seq.add_odometry(k * DT, odometry[k])
        out += seq.add_thrust(k * DT, thrust[k])
    return out


def test_window_default_is_the_params_file_value() -> None:
    assert REORDER_WINDOW_STEPS == 10 == observer_defaults()['reorder_window_steps']
    assert _sequencer().reorder_window_steps == 10
    with pytest.raises(ValueError, match='reorder_window_steps must be an integer >= 0'):
        ObserverSequencer(ObserverStepper(observer_defaults()), -1)
    with pytest.raises(ObserverError, match='reorder_window_steps'):
        build_observer({**observer_defaults(), 'reorder_window_steps': -1})


@pytest.mark.parametrize('late_by', [1, 4, REORDER_WINDOW_STEPS])
def test_a_command_late_within_the_window_gives_the_in_order_outputs(late_by: int) -> None:
    """thrust(k) after odometry(k+1+late_by): every step waits for it, nothing is held."""
    n = 40
    seq = _sequencer()
    odometry, thrust = _inputs(n)
    out: list[tuple[int, object]] = []
    for k in range(n):
        out += seq.add_odometry(k * DT, odometry[k])
        j = k - 1 - late_by  # the command that is late_by steps behind odometry(k)
        if j >= 0:
            out += seq.add_thrust(j * DT, thrust[j])
    for j in range(max(0, n - 1 - late_by), n):
        out += seq.add_thrust(j * DT, thrust[j])
    assert out == _in_order(n)  # the same floats, bit for bit
    assert seq.late_steps == 0 and seq.max_wait_steps == late_by


def test_beyond_the_window_the_step_holds_the_last_command() -> None:
    window = 3
    seq = _sequencer(window)
    odometry, thrust = _inputs(10)
    assert [t for t, _ in seq.add_odometry(0, odometry[0])] == [0]
    for k in range(1, window + 2):  # odometry(1) .. odometry(1 + window): waiting
        assert seq.add_odometry(k * DT, odometry[k]) == []
    # odometry(2 + window): step 1 goes on with the held command (zero), counted as late
    assert [t for t, _ in seq.add_odometry((window + 2) * DT, odometry[window + 2])] == [DT]
    assert seq.late_steps == 1
    with pytest.raises(ValueError, match='stale'):
        seq.add_thrust(0, thrust[0])  # too late now


def test_window_zero_is_the_earlier_rule() -> None:
    seq = _sequencer(0)
    odometry, _ = _inputs(3)
    seq.add_odometry(0, odometry[0])
    assert seq.add_odometry(DT, odometry[1]) == []  # waits for thrust(0) ...
    assert [t for t, _ in seq.add_odometry(2 * DT, odometry[2])] == [DT]  # ... until this
    assert seq.late_steps == 1


def test_a_newer_command_ends_the_wait_at_once() -> None:
    """Each topic comes in order: thrust(1) here means thrust(0) will never come."""
    seq = _sequencer()
    odometry, thrust = _inputs(3)
    seq.add_odometry(0, odometry[0])
    assert seq.add_odometry(DT, odometry[1]) == []
    # e.g. the controller's watchdog commanding zero thrust at the current step
    assert [t for t, _ in seq.add_thrust(DT, thrust[1])] == [DT]
    assert seq.late_steps == 1
    assert [t for t, _ in seq.add_odometry(2 * DT, odometry[2])] == [2 * DT]  # thrust(1) used
    assert seq.late_steps == 1


# -- exact-stamp synchronisers ----------------------------------------------------------------

def test_synchroniser_takes_reordering_between_topics_within_its_queue() -> None:
    sync: ExactTimeSynchronizer[int] = ExactTimeSynchronizer(('a', 'b'), queue_size=50)
    out = []
    for k in range(30):  # topic a 30 steps ahead of topic b
        out += sync.add('a', k * DT, k)[1]
    for k in range(30):
        out += sync.add('b', k * DT, -k)[1]
    assert [t for t, _ in out] == [k * DT for k in range(30)]
    assert sync.stats.dropped_incomplete == sync.stats.overflow == 0


def test_synchroniser_drops_a_step_only_once_its_message_is_lost() -> None:
    sync: ExactTimeSynchronizer[int] = ExactTimeSynchronizer(('a', 'b'))
    for k in range(4):
        sync.add('a', k * DT, k)
    sync.add('b', 0, 0)
    sync.add('b', 2 * DT, 2)  # b skipped step 1: b comes in order, so b(1) is lost
    assert sync.stats.emitted == 2 and sync.stats.dropped_incomplete == 1
    assert sync.add('b', DT, 1) == ('stale', [])


def test_rover_nodes_keep_as_many_incomplete_steps_as_a_subscription_keeps() -> None:
    import rclpy
    from rclpy.context import Context

    from rover_common.ros import STEP_SUB_QOS
    from rover_slam.slam_node import SlamNode
    ctx = Context()
    rclpy.init(context=ctx)
    node = SlamNode(context=ctx)
    try:
        assert node.sync.queue_size == STEP_SUB_QOS.depth == 1000
    finally:
        node.destroy_node()
        rclpy.try_shutdown(context=ctx)
