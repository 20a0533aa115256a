"""When a run is over: the goal plus a settle time, no progress, or the duration (pure).

One object, used by the headless runner and the launcher's monitor (the simulator uses
:func:`last_step`), so they end a run on the same step.

**No progress** (ours, issue 17): a run that for ``no_progress_s`` (the simulator's
``no_progress_s`` parameter; 0 = never) has neither come ``PROGRESS_M`` closer to the goal
than ever before nor entered ground it had not been on (a square of ``PROGRESS_CELL_M`` not
visited before) ends with the reason ``'no progress for N s'`` instead of circling until the
duration runs out. Both use the SLAM estimate (what the rover knows). New ground counts so
that a long detour around a hazard is progress; an orbit or a stall revisits its ground.

Ground it had been on counts against it even while it enters fresh squares now and then: a
rover that has spent ``no_progress_s`` since its distance last reached a new best on ground it
had already been on (in a square it first entered more than ``PROGRESS_FRESH_S`` before) ends
the same way. So a rover that wanders back and forth by the goal, re-driving its own tracks
with a fresh square every half minute but never closer (goalside world 162 of seed 11: between
two discs, 1.25 m from the goal at best), ends as no progress; a detour, however long, that
drives on fresh ground (goalside world 190: 270 s without a new best, around both discs, about
70 s of it on old ground) goes on until it gets closer. The time without progress
(:class:`ProgressClock`) is the larger of the two.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from rover_common.codec import step_time_ns

GOAL_SETTLE_S = 2.0  # ours: after the goal is reached the run goes on this long (at rest)
PROGRESS_M = 0.05    # ours: progress = the distance to the goal comes this far below its best,
PROGRESS_CELL_M = 0.25  # ours: ... or the rover enters a square of this side not visited before
PROGRESS_FRESH_S = 20.0  # ours: a square is fresh ground this long after it is first entered
NO_PROGRESS_KIND = 'no_progress'
UNCERTAIN_KIND = 'goal_uncertain'
RELOCALISING, UNCERTAIN = 2, 3   # Velocity.goal_status codes (rover_common.messages.GOAL_STATUSES)


class ProgressClock:
    """Time without progress [s]: since closer to the goal than ever or new ground, or on old.

    Progress: the distance to the goal comes ``progress_m`` below its best, or the position
    (when given) enters a ``cell_m`` square never visited before. :meth:`update` returns the
    larger of the time since the last progress and the time spent, since the last new best,
    in squares first entered more than ``fresh_s`` before (old ground; a step counts its
    period). :attr:`best_ns` is the stamp of the last new best.
    """

    def __init__(self, progress_m: float = PROGRESS_M, cell_m: float = PROGRESS_CELL_M,
                 fresh_s: float = PROGRESS_FRESH_S) -> None:
        self.progress_m = progress_m
        self.cell_m = cell_m
        self.fresh_s = fresh_s
        self.best_m: float | None = None
        self.best_ns = 0
        self.last_ns = 0
        self.old_ground_ns = 0   # time on old ground since the last new best [ns]
        self._prev_ns: int | None = None
        self._first_ns: dict[tuple[int, int], int] = {}   # square -> when first entered

    def fresh(self) -> ProgressClock:
        """Return a new clock with the same constants (a restart)."""
        return ProgressClock(self.progress_m, self.cell_m, self.fresh_s)

    def update(self, stamp_ns: int, distance_m: float,
               position: tuple[float, float] | None = None) -> float:
        """Take the step's distance (and position); return the time without progress [s]."""
        progressed = False
        if self.best_m is None or distance_m <= self.best_m - self.progress_m:
            self.best_m, self.best_ns, progressed = distance_m, stamp_ns, True
            self.old_ground_ns = 0
        if position is not None:
            cell = (math.floor(position[0] / self.cell_m), math.floor(position[1] / self.cell_m))
            first = self._first_ns.setdefault(cell, stamp_ns)
            if first == stamp_ns:
                progressed = True
            elif (not progressed and self._prev_ns is not None
                  and (stamp_ns - first) * 1e-9 > self.fresh_s):
                self.old_ground_ns += stamp_ns - self._prev_ns
        self._prev_ns = stamp_ns
        if progressed:
            self.last_ns = stamp_ns
        return max(stamp_ns - self.last_ns, self.old_ground_ns) * 1e-9

    def since_best_s(self, stamp_ns: int) -> float:
        """Time since the distance last reached a new best [s] (0 before any step)."""
        return 0.0 if self.best_m is None else (stamp_ns - self.best_ns) * 1e-9


def longest_without_progress_s(stamps_ns: list[int], distances_m: list[float],
                               relocalising: list[bool] | None = None,
                               positions: list[tuple[float, float]] | None = None,
                               progress_m: float = PROGRESS_M,
                               cell_m: float = PROGRESS_CELL_M,
                               fresh_s: float = PROGRESS_FRESH_S) -> float:
    """Return the longest stretch without progress of a run [s], as :class:`RunEnd` times it.

    (:class:`ProgressClock` over the steps, restarted at every step flagged ``relocalising``.)
    """
    clock, worst = ProgressClock(progress_m, cell_m, fresh_s), 0.0
    for i, (t, d) in enumerate(zip(stamps_ns, distances_m)):
        if relocalising is not None and relocalising[i]:
            clock = clock.fresh()
            continue
        worst = max(worst, clock.update(t, d, None if positions is None else positions[i]))
    return worst


# How a run ended -> its exit code, for the launcher and for a simulator that ends the run
# itself (``end_run``); docs/launcher.md lists them.
EXIT_CODES = {'goal': 0, 'duration': 1, 'config': 2, 'node_died': 3, 'stalled': 4,
              'wall_timeout': 5, 'foreign': 6, 'recording_failed': 7, NO_PROGRESS_KIND: 8,
              UNCERTAIN_KIND: 9, 'interrupted_sigint': 130, 'interrupted_sigterm': 143}


def last_step(duration_s: float, dt_s: float) -> int:
    """Return the index of the last step a run of ``duration_s`` publishes (t_k <= duration)."""
    return int(math.floor(duration_s / dt_s + 1e-9))


def last_step_ns(duration_s: float, dt_s: float) -> int:
    """Return the stamp of that last step [ns]."""
    return step_time_ns(last_step(duration_s, dt_s), dt_s)


@dataclass
class RunEnd:
    """Decides, step by step, whether the run is over.

    ``update(stamp_ns, hold, distance_m)`` is called once per step in stamp order with the
    guidance's hold flag (``Velocity.hold``: the goal is reached) and the estimated distance
    to the goal; it returns ``'goal'`` once the goal was reached ``settle_s`` ago,
    ``'no progress for N s'`` (:attr:`kind` ``'no_progress'``) once the time without progress
    (:class:`ProgressClock`) reaches ``no_progress_s`` (0, or no distance given: never),
    ``'duration'`` at the last step, else None.
    """

    duration_s: float
    dt_s: float
    settle_s: float = GOAL_SETTLE_S
    no_progress_s: float = 0.0
    goal_ns: int | None = field(default=None, init=False)
    reason: str | None = field(default=None, init=False)
    kind: str | None = field(default=None, init=False)
    goal_status: int = field(default=0, init=False)   # the status at the hold
    radius95_m: float | None = field(default=None, init=False)
    _progress: ProgressClock = field(default_factory=ProgressClock, init=False, repr=False)

    @property
    def last_ns(self) -> int:
        """The stamp of the last step of the duration [ns]."""
        return last_step_ns(self.duration_s, self.dt_s)

    @property
    def goal_time_s(self) -> float | None:
        """When the goal was first reached [s], None before."""
        return None if self.goal_ns is None else self.goal_ns * 1e-9

    def update(self, stamp_ns: int, hold: bool, distance_m: float | None = None, *,
               position: tuple[float, float] | None = None, goal_status: int = 0,
               radius95_m: float | None = None) -> str | None:
        """Take step ``stamp_ns``; the reason the run ends with it, or None.

        ``distance_m`` and ``position`` are the SLAM estimate's distance to the goal and
        position (:class:`ProgressClock`; no distance: no 'no progress' end).

        ``goal_status`` is ``Velocity.goal_status`` (``messages.GOAL_STATUSES``): a hold with
        status 3 (uncertain) ends as ``'goal reached, uncertain (95 % radius X m)'`` (kind
        ``'goal_uncertain'``, X = ``radius95_m``); while re-localising (2) the rover is
        progressing by definition (its detour is bounded by the guidance).
        """
        if self.reason is not None:
            return self.reason
        if hold and self.goal_ns is None:
            self.goal_ns = stamp_ns
            self.goal_status = goal_status
            self.radius95_m = radius95_m
        stalled = 0.0
        if goal_status == RELOCALISING:
            self._progress = self._progress.fresh()
        elif distance_m is not None and self.goal_ns is None:
            stalled = self._progress.update(stamp_ns, distance_m, position)
        if self.goal_ns is not None and stamp_ns * 1e-9 - self.goal_ns * 1e-9 >= self.settle_s:
            if self.goal_status == UNCERTAIN:
                r = 'n/a' if self.radius95_m is None else f'{self.radius95_m:.2f}'
                self.reason = f'goal reached, uncertain (95 % radius {r} m)'
                self.kind = UNCERTAIN_KIND
            else:
                self.reason = self.kind = 'goal'
        elif self.no_progress_s > 0.0 and stalled >= self.no_progress_s:
            self.reason, self.kind = f'no progress for {self.no_progress_s:g} s', NO_PROGRESS_KIND
        elif stamp_ns >= self.last_ns:
            self.reason = self.kind = 'duration'
        return self.reason
