"""The launcher's pure step assembly (rover_bringup.run.assembler): order, fakes, lost steps."""
from __future__ import annotations

from rover_bringup.run.assembler import StepAssembler, StepLog
from rover_common.messages import (Disturbance, Pose2D, RoughTerrain, SlamPose, Thrust,
                                   TruthTwist, Velocity)

STEP = 90_000_000
KEYS = ('a', 'b', 'c')


def _asm(grace_s: float = 1.0) -> StepAssembler:
    return StepAssembler(KEYS, STEP, grace_s)


def test_steps_complete_in_stamp_order_whatever_the_arrival_order() -> None:
    asm = _asm()
    asm.clock(STEP)
    assert asm.offer('a', STEP, 'a1') == []  # step 1 first, from one writer
    assert asm.offer('b', STEP, 'b1') == []
    assert asm.offer('c', STEP, 'c1') == []  # step 1 complete, but step 0 is not
    assert asm.offer('a', 0, 'a0') == [] and asm.offer('b', 0, 'b0') == []
    assert asm.missing() == ['c']
    done = asm.offer('c', 0, 'c0')
    assert [t for t, _ in done] == [0, STEP]
    assert done[0][1] == {'a': 'a0', 'b': 'b0', 'c': 'c0'}
    assert asm.next_ns == 2 * STEP and asm.lost == []


def test_a_duplicate_keeps_the_first_and_a_taken_step_is_not_reopened() -> None:
    asm = _asm()
    asm.clock(0)
    asm.offer('a', 0, 'first')
    asm.offer('a', 0, 'second')
    asm.offer('b', 0, 'b')
    (t, group), = asm.offer('c', 0, 'c')
    assert group['a'] == 'first'
    assert asm.offer('a', 0, 'late') == [] and asm.next_ns == STEP


def test_a_value_ahead_of_the_clock_is_replaced_by_the_one_in_time() -> None:
    asm = _asm()
    asm.clock(0)
    for k in KEYS:
        asm.offer(k, 0, k)
    asm.offer('a', STEP, 'fake')  # stamped ahead of the clock (still at step 0)
    asm.clock(STEP)
    asm.offer('b', STEP, 'b')
    assert asm.offer('a', STEP, 'real') == []  # in time: replaces the fake
    (t, group), = asm.offer('c', STEP, 'c')
    assert t == STEP and group['a'] == 'real'


def test_an_early_value_alone_is_final_once_the_clock_has_passed_its_step() -> None:
    asm = _asm()
    for k in KEYS:  # all three before any clock tick: not early
        asm.offer(k, 0, k)
    asm.clock(0)
    for k in KEYS:
        asm.offer(k, STEP, k)  # ahead of the clock (0)
    assert asm.next_ns == STEP
    assert [t for t, _ in asm.clock(STEP)] == []  # the clock at the step: not past it
    assert [t for t, _ in asm.clock(2 * STEP)] == [STEP]


def test_a_step_that_can_no_longer_complete_is_given_up_after_the_grace() -> None:
    asm = _asm(grace_s=1.0)
    asm.clock(2 * STEP)
    asm.offer('a', 0, 'a0')
    asm.offer('b', 0, 'b0')  # step 0 never gets 'c'
    assert asm.poll(10.0) == []  # no later step complete: it may still come
    for k in KEYS:
        asm.offer(k, STEP, k)  # step 1 complete: every writer has moved past step 0
    assert asm.poll(20.0) == []  # known lost from now on
    assert asm.poll(20.9) == []  # within the grace (a late writer may still deliver)
    done = asm.poll(21.0)
    assert asm.lost == [0] and [t for t, _ in done] == [STEP] and asm.next_ns == 2 * STEP


def test_a_late_value_within_the_grace_completes_its_step() -> None:
    asm = _asm(grace_s=1.0)
    asm.clock(STEP)
    for k in KEYS:
        asm.offer(k, STEP, k)
    asm.offer('a', 0, 'a0')
    asm.offer('b', 0, 'b0')
    assert asm.poll(5.0) == []
    done = asm.offer('c', 0, 'c0')  # e.g. a command computed late, after a watchdog's
    assert [t for t, _ in done] == [0, STEP] and asm.lost == []


def _values(k: int, *, detected: bool = False, moving: bool = True) -> dict[str, object]:
    return {'ground_truth': Pose2D(0.1 * k, 2.0, 0.0), 'ground_truth_twist': TruthTwist(0.1, 0.0),
            'slam_pose': SlamPose(Pose2D(0.1 * k, 2.0, 0.0), (0.0,) * 6),
            'slam_landmarks': [(1.0, 1.0)] * k, 'disturbance': Disturbance(0.0, 0.0),
            'rough_terrain': RoughTerrain(detected, 0.0, 1.0),
            'setpoint': Pose2D(1.0, 2.0, 0.0),
            'velocity': Velocity(0.05 if moving else 0.0, 0.0), 'thrust': Thrust(0.5, 0.0)}


def test_the_step_log_counts_onsets_keeps_the_last_map_and_ends_on_the_duration() -> None:
    log = StepLog(duration_s=0.27, dt_s=0.09)  # steps 0..3
    reasons = [log.take(k * STEP, _values(k, detected=k in (1, 3))) for k in range(4)]
    assert reasons == [None, None, None, 'duration']
    assert log.detections == 2  # onsets at steps 1 and 3
    assert [r['t_s'] for r in log.rows] == [k * STEP * 1e-9 for k in range(4)]
    assert log.final_landmarks == [(1.0, 1.0)] * 3
    assert log.take(4 * STEP, _values(4)) == 'duration' and len(log.rows) == 4  # not logged


def test_the_step_log_ends_the_settle_time_after_the_goal() -> None:
    log = StepLog(duration_s=100.0, dt_s=1.0)  # settle 2 s: steps 1 (goal), 2, 3 (end)
    reasons = [log.take(k * 1_000_000_000, _values(k, moving=k == 0)) for k in range(5)]
    assert reasons == [None, None, None, 'goal', 'goal'] and log.goal_time_s == 1.0
    assert len(log.rows) == 4


def test_the_step_log_without_keep_rows_holds_no_row_and_gives_each_to_its_sinks() -> None:
    given: list[dict[str, float]] = []
    log = StepLog(duration_s=0.27, dt_s=0.09, keep_rows=False, sinks=(given.append,))
    for k in range(5):
        log.take(k * STEP, _values(k))
    assert log.rows == [] and log.steps == 4  # steps 0..3; the one after the end is not logged
    assert [r['t_s'] for r in given] == [k * STEP * 1e-9 for k in range(4)]
    kept = StepLog(duration_s=0.27, dt_s=0.09)
    for k in range(4):
        kept.take(k * STEP, _values(k))
    assert kept.rows == given  # the same rows, kept or streamed
