"""The launcher in parts: a run of the rover graph, from its configuration to its outcome.

* :mod:`.assembler` -- pure: step rows from stamped values, the end rule (shared with the
  headless runner), and the stamp-keyed step assembly of a passive observer;
* :mod:`.plan` -- pure: a :class:`~.plan.LaunchConfig` resolved once into a
  :class:`~.plan.RunPlan` (every node's values and overrides, the limits);
* :mod:`.monitor` -- the monitor node around the assembler;
* :mod:`.supervisor` -- child processes: spawn environment, command lines, exits, stopping;
* :mod:`.graph_run` -- one run: start, spin, stop, summary, its one :class:`~.graph_run.Outcome`;
  ``launch_rovers``;
* :mod:`.stop` -- the stop of a run in phases, and the signals that hurry it;
* :mod:`.cli` -- the command line (``python -m rover_bringup.launcher``).

This package imports nothing itself, so that the headless runner can use the assembler
without rclpy.
"""
