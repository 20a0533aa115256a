"""When a run is over: the scenario's duration, or the goal plus a settle time (pure).

One object, used by the headless runner, the launcher's monitor and the simulator, so the
three end a run on the same step.
"""
from __future__ import annotations

import math
from dataclasses import dataclass, field

from rover_common.codec import step_time_ns

GOAL_SETTLE_S = 2.0  # ours: after the goal is reached the run goes on this long (at rest)

# How a run ended -> its exit code, for the launcher and for a simulator that ends the run
# itself (``end_run``); docs/launcher.md lists them.
EXIT_CODES = {'goal': 0, 'duration': 1, 'config': 2, 'node_died': 3, 'stalled': 4,
              'wall_timeout': 5, 'foreign': 6, 'recording_failed': 7, 'interrupted_sigint': 130,
              'interrupted_sigterm': 143}


def last_step(duration_s: float, dt_s: float) -> int:
    """Return the index of the last step a run of ``duration_s`` publishes (t_k <= duration)."""
    return int(math.floor(duration_s / dt_s + 1e-9))


def last_step_ns(duration_s: float, dt_s: float) -> int:
    """Return the stamp of that last step [ns]."""
    return step_time_ns(last_step(duration_s, dt_s), dt_s)


@dataclass
class RunEnd:
    """Decides, step by step, whether the run is over.

    ``update(stamp_ns, hold)`` is called once per step in stamp order with the guidance's
    hold flag (``Velocity.hold``: the goal is reached); it returns ``'goal'`` once the goal
    was reached ``settle_s`` ago, ``'duration'`` at the last step, else None.
    """

    duration_s: float
    dt_s: float
    settle_s: float = GOAL_SETTLE_S
    goal_ns: int | None = field(default=None, init=False)
    reason: str | None = field(default=None, init=False)

    @property
    def last_ns(self) -> int:
        """The stamp of the last step of the duration [ns]."""
        return last_step_ns(self.duration_s, self.dt_s)

    @property
    def goal_time_s(self) -> float | None:
        """When the goal was first reached [s], None before."""
        return None if self.goal_ns is None else self.goal_ns * 1e-9

    def update(self, stamp_ns: int, hold: bool) -> str | None:
        """Take step ``stamp_ns``; the reason the run ends with it, or None."""
        if self.reason is not None:
            return self.reason
        if hold and self.goal_ns is None:
            self.goal_ns = stamp_ns
        if self.goal_ns is not None and stamp_ns * 1e-9 - self.goal_ns * 1e-9 >= self.settle_s:
            self.reason = 'goal'
        elif stamp_ns >= self.last_ns:
            self.reason = 'duration'
        return self.reason
