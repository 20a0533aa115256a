"""Bounded waits on the steady clock: the tests wait for a condition, never for a fixed time.

A timeout here is a hang guard, not a timing claim: it is generous, and how long things take is
measured in ``bench/``, not asserted in a test.
"""
from __future__ import annotations

import time
from typing import Callable


def wait_until(condition: Callable[[], bool], timeout_s: float, *, poll_s: float = 0.05) -> bool:
    """Poll ``condition`` until it holds or ``timeout_s`` pass on ``time.monotonic()``.

    Returns whether it held (checked once more at the deadline).
    """
    deadline = time.monotonic() + timeout_s
    while not condition():
        left = deadline - time.monotonic()
        if left <= 0:
            return bool(condition())
        time.sleep(min(poll_s, left))
    return True
