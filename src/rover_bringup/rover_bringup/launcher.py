"""Launcher: the whole rover graph in one process (one executor) or as one process per node.

    python -m rover_bringup.launcher [--processes one|many] [--clock lockstep|realtime] ...

The command (``launch_graph``: :func:`run`) of :mod:`rover_bringup.run.cli`, which documents
every option and exit code. The launcher's parts live in :mod:`rover_bringup.run`: the plan
(``LaunchConfig``), the monitor, the supervisor, ``GraphRun`` and its ``Outcome``; their
public names are re-exported here.
"""
from __future__ import annotations

import gc
import sys
from typing import Sequence

from rover_bringup.run.cli import main, parse_rover, per_rover_path
from rover_bringup.run.graph_run import EXIT_CODES, GraphRun, Outcome, launch, launch_rovers
from rover_bringup.run.monitor import MONITOR_TOPICS, MonitorNode
from rover_bringup.run.plan import (STALL_TIMEOUT_S, WATCHDOG_PERIODS, LaunchConfig, RunPlan,
                                    array_limits, node_overrides, plan_run)
from rover_bringup.run.supervisor import Supervisor, describe_exit, stop_children

__all__ = ['EXIT_CODES', 'GraphRun', 'LaunchConfig', 'MONITOR_TOPICS', 'MonitorNode', 'Outcome',
           'RunPlan', 'STALL_TIMEOUT_S', 'Supervisor', 'WATCHDOG_PERIODS', 'array_limits',
           'describe_exit', 'launch', 'launch_rovers', 'main', 'node_overrides', 'parse_rover',
           'per_rover_path', 'plan_run', 'run', 'stop_children']


def run(argv: Sequence[str] | None = None) -> int:
    """Run the command: :func:`main`, then a quick exit; return the exit code (EXIT_CODES).

    When ``main`` returns, the run is over (the bag closed, the summary written). The objects
    left are frozen (``gc.freeze``) so that the interpreter's last garbage collection does not
    walk them: under load (2 CPU hogs on 2 cores) that collection kept a finished launcher
    alive 3.4-4.2 s, frozen it exits in 0.5-0.8 s. (A bridge server stop left to its daemon
    thread is not waited for either way.)
    """
    code = main(argv)
    gc.freeze()
    return code


if __name__ == '__main__':
    sys.exit(run())
