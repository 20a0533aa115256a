"""Issue 16, item 3: a live replay of the sensor topics reproduces the recorded run.

The bag (the session's short run, recorded as the launcher records: causal log times) is
played with ``--clock`` -- /rover/odometry and /rover/landmark_detections and the recorded
/clock -- into the four autonomy nodes on use_sim_time (dac_observer, ekf_slam,
potential_guidance, di_controller: real node classes, one fresh context with the run's
params, spun by the executor ``ros2 run`` uses); the player has its own context, as a
separate ``play`` process would. Every /control/thrust the controller publishes must be the
recorded one, byte for byte, and no node may drop, hold or lose anything.
"""
from __future__ import annotations

import struct
import tempfile
import threading
from pathlib import Path
from typing import Any

import pytest
import rclpy
from geometry_msgs.msg import WrenchStamped
from rclpy.context import Context
from rclpy.signals import SignalHandlerOptions

from rover_bag import BagReader, PlayOptions, Player, PlayStats
from rover_bag.player import clock_first
from rover_bringup.replay_offline import init_context, shutdown, spin_until, typed_params
from rover_bringup.run_context import load_run_context
from rover_common import graph
from rover_common.ros import make_executor

AUTONOMY = ('dac_observer', 'ekf_slam', 'potential_guidance', 'di_controller')
SENSORS = ('/rover/odometry', '/rover/landmark_detections')
CLOCK = '/clock'
DT_NS = 90_000_000


def _stamp_ns(data: bytes) -> int:
    """header.stamp / Clock value of little-endian CDR (what the graph writes)."""
    sec, nanosec = struct.unpack_from('<iI', data, 4)
    return sec * 1_000_000_000 + nanosec


def test_graph_bag_log_times_are_the_steps_sim_times(run_bag: Path) -> None:
    """Each stamped message is logged at its own step's time, monotone, tick k first."""
    with BagReader(run_bag, recover=True) as bag:  # recover: file order, as written
        written = list(bag.messages())
    log_times = [m.log_time_ns for m in written]
    assert log_times == sorted(log_times), 'log times must not go back in the file'
    stamped = [m for m in written if not m.topic.startswith('/viz/')]
    assert all(m.log_time_ns == _stamp_ns(m.data) for m in stamped)
    odometry = [m.log_time_ns for m in stamped if m.topic == '/rover/odometry']
    assert len(odometry) == 201 and {b - a for a, b in zip(odometry, odometry[1:])} == {DT_NS}
    with BagReader(run_bag) as bag:  # the player's order: log time, the clock first
        ticks: set[int] = set()
        for m in clock_first(bag.messages(), CLOCK):
            if m.topic == CLOCK:
                ticks.add(m.log_time_ns)
            elif not m.topic.startswith('/viz/'):
                assert _stamp_ns(m.data) in ticks, f'{m.topic} before its /clock tick'


def _replay(bag_path: Path, rate: float, window_steps: int) -> tuple[list[bytes], dict[str, Any],
                                                                     PlayStats]:
    """Play the sensor topics into the four nodes; the thrust they publish, stats, play stats."""
    with BagReader(bag_path) as bag:
        run = load_run_context(bag)
    tmp = tempfile.TemporaryDirectory(prefix='rover_live_replay_')
    params, scenario = run.write(tmp.name)
    ctx = init_context(params)
    player_ctx = Context()
    rclpy.init(context=player_ctx, signal_handler_options=SignalHandlerOptions.NO)
    nodes: list[Any] = []
    executor = None
    player = None
    try:
        for name in AUTONOMY:
            over: dict[str, Any] = {'scenario_file': str(scenario) if scenario else ''}
            if name == 'dac_observer':
                over['reorder_window_steps'] = window_steps
            nodes.append(graph.NODES[name].node_class()(
                context=ctx, parameter_overrides=typed_params(name, over)))
        got: list[bytes] = []
        sink = rclpy.create_node('live_replay_sink', context=ctx)
        nodes.append(sink)
        sink.create_subscription(WrenchStamped, graph.default_name('thrust'),
                                 lambda data: got.append(bytes(data)), 1000, raw=True)
        executor = make_executor(ctx)  # as ros2 run (rover_common.ros.run_node)
        for n in nodes:
            executor.add_node(n)
        player = Player.create(bag_path, context=player_ctx, options=PlayOptions(
            rate=rate, topics=SENSORS, clock_hz=40.0, wait_for_subscribers_s=20.0))
        assert spin_until(executor, lambda: all(n.ready.announced for n in nodes[:4]), 30.0,
                          0.02), 'the nodes never matched the player'
        result: list[PlayStats] = []
        thread = threading.Thread(target=lambda: result.append(player.play()), daemon=True)
        thread.start()
        # bounded: the run is 18 s of bag; the commands follow the last step at once
        spin_until(executor, lambda: not thread.is_alive() and len(got) >= 201,
                   18.0 / rate + 60.0, 0.02)
        thread.join(timeout=5.0)
        stats = {n.get_name(): n.stats() for n in nodes[:4]}
        return got, stats, result[0]
    finally:
        if player is not None:
            player.close()
        shutdown(ctx, executor, nodes)
        rclpy.try_shutdown(context=player_ctx)
        tmp.cleanup()


@pytest.mark.parametrize('rate', [2.0, 4.0])  # 1x: the same order, 18 s of waiting
def test_live_replay_reproduces_the_recorded_thrust(run_bag: Path, rate: float) -> None:
    """Bit-identical /control/thrust, 0 drops, no held command, at 2x and 4x.

    The observer's window is the whole run here: what this checks is that the replay's
    order reproduces the run (causal log times, the clock first, each command waited for),
    not how fast this machine computes a step -- the default window (10 steps) covers
    0.9 s / rate of lag, and a loaded machine can starve a 4x replay for longer (timing
    belongs in bench/).
    """
    with BagReader(run_bag) as bag:
        recorded = [m.data for m in bag.messages([graph.default_name('thrust')])]
    assert len(recorded) == 201
    got, stats, played = _replay(run_bag, rate, window_steps=len(recorded))
    assert played.published == {t: 201 for t in (CLOCK, *SENSORS)} and not played.stopped, played
    assert {n: s['dropped'] for n, s in stats.items()} == {n: {} for n in AUTONOMY}, stats
    assert stats['dac_observer']['late_steps'] == 0, stats['dac_observer']
    for name in AUTONOMY[1:]:
        sync = stats[name]['sync']
        assert sync['emitted'] == 201 and sync['dropped_incomplete'] == sync['overflow'] == 0, \
            (name, sync)
    assert len(got) == len(recorded), (len(got), stats)
    different = [k for k, (a, b) in enumerate(zip(got, recorded)) if a != b]
    assert not different, f'{len(different)} commands differ, the first at step {different[0]}'
