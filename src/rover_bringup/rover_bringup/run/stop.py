"""The stop of a run: its phases in order, and the signals that hurry it.

:class:`GraphStop` (a part of :class:`~.graph_run.GraphRun`) stops the graph in phases,
logged in ``stop_log`` and in the summary (``graph.stop_phases``): stop the simulator, drain,
interrupt the other nodes, close the bag, close the viewers (the Foxglove bridge: at most
``foxglove_bridge.STOP_TIMEOUT_S``, whatever a client does), stop and reap the children,
destroy the nodes, shut down. The bag is always closed before the bridge is stopped, so a
viewer can never keep it open.

:class:`StopSignals` takes SIGINT/SIGTERM for the runs of one process: a signal while a run
goes on ends it; a signal during the stop hurries it (the children are killed at once, the
phase in progress is cut short, never the bag's close, and the drain is skipped); a signal
while hurried exits the process at once with the signal's exit code. So SIGINT always works.
"""
from __future__ import annotations

import itertools
import os
import signal
import sys
import time
from typing import Any, Callable, Sequence

import rclpy

from rover_common.run_end import EXIT_CODES


# the phases of a stop, in order (GraphStop.stop; 'close bag' is never cut short)
STOP_PHASES = ('stop simulator', 'drain', 'interrupt nodes', 'close bag', 'close viewers',
               'stop children', 'destroy nodes', 'shutdown')


class StopInterrupted(BaseException):
    """A signal during a stop phase: the phase is cut short.

    A BaseException, so that no ``except Exception`` in the phase swallows it.
    """


def interrupted_kind(signum: int) -> str:
    """Return the end's kind (an EXIT_CODES key) of a run interrupted by ``signum``."""
    return 'interrupted_sigint' if signum == signal.SIGINT else 'interrupted_sigterm'


class GraphStop:
    """The stop of a :class:`~.graph_run.GraphRun` (its phases, hurried by a signal).

    A part of GraphRun: it uses the run's graph (``supervisor``, ``executor``, ``monitor``,
    ``recorder``, the viewers and nodes, ``sim_stats()``, ``failed_topics()``) and keeps the
    stop's state (:meth:`_init_stop`).
    """

    # the run's parts this uses (set by GraphRun)
    context: Any
    supervisor: Any
    executor: Any
    monitor: Any
    recorder: Any
    published_steps: int | None
    _final_sim_stats: dict[str, Any] | None
    _nodes: list[Any]
    _viewers: list[Any]
    sim_node: Any
    stop_signal: list[int]   # the signals StopSignals received while the run went on

    def _init_stop(self) -> None:
        self.stop_s: float | None = None  # graph stopped and bag finalised, after the end [s]
        self.stopping = False  # stop() has begun
        self.hurried: int | None = None  # the signal that hurried the stop (None: not hurried)
        self.stop_log: list[str] = []  # the stop's phases as they begin ('... cut short')
        self.stop_phase_s: dict[str, float] = {}  # how long each phase took [s, steady clock]
        self.interruptible = False  # the phase in progress may be cut short (StopSignals)
        self.phase: str | None = None  # the stop phase in progress
        self.exit_after_phase: int | None = None  # exit with this code once the phase is done

    def stop(self) -> None:
        """Stop the graph in STOP_PHASES order: simulator, drain, nodes, bag, viewers, children.

        The bag is closed before any viewer (the Foxglove bridge) is stopped. A signal during
        the stop (:class:`StopSignals`, :meth:`hurry`) cuts the phase in progress short, but
        never the bag's close, and skips the drain.
        """
        t_stop = time.monotonic()
        self.stopping = True
        sup = self.supervisor

        def stop_simulator() -> None:
            if self.sim_node is not None:
                self.sim_node.stop()
            if sup is not None:
                # the simulator first: a node stopping before it would make its last step
                # count as a late command in real-time mode. It stops stepping within one
                # loop of run_node (0.1 s).
                sup.interrupt(['simulator'])
        self._phase('stop simulator', stop_simulator)
        # The other nodes finish the step in flight while the monitor and recorder drain it;
        # then they are signalled and the bag is finalised before their exits are awaited.
        if self.hurried is None:
            self._phase('drain', self._drain)
        if sup is not None:
            self._phase('interrupt nodes', lambda: sup.interrupt(
                [n for n, _ in sup.children if n != 'simulator']))
        if self.recorder is not None:
            self._phase('close bag', self._close_bag, interruptible=False)
        if self._viewers:  # after the bag: a stuck viewer never keeps the bag open
            self._phase('close viewers', self._close_viewers)
        self.stop_s = time.monotonic() - t_stop  # graph stopped, bag finalised
        if sup is not None:  # escalate (SIGTERM, SIGKILL) and reap every child
            self._phase('stop children', lambda: sup.stop(0.2 if self.hurried else 3.0))
        self.published_steps = self._published_steps()  # the simulator's stats file (exited)
        self._final_sim_stats = self.sim_stats()
        self._phase('destroy nodes', self._destroy_nodes)
        if sup is not None:
            sup.close()

        def shutdown() -> None:
            if self.executor is not None:
                try:
                    self.executor.shutdown(timeout_sec=0.1 if self.hurried else 1.0)
                except Exception:  # noqa: BLE001
                    pass
            rclpy.try_shutdown(context=self.context)
        self._phase('shutdown', shutdown)

    def _phase(self, name: str, run: Callable[[], None], interruptible: bool = True) -> None:
        """Run the stop phase ``name``; a signal (StopInterrupted) may cut it short."""
        self.stop_log.append(name)
        self.phase = name
        t0 = time.monotonic()
        try:
            self.interruptible = interruptible
            run()
        except StopInterrupted:
            self.stop_log.append(f'{name} cut short')
        finally:
            self.interruptible = False
            self.phase = None
            self.stop_phase_s[name] = round(time.monotonic() - t0, 3)
        if self.exit_after_phase is not None:  # a last signal came during the bag's close
            os._exit(self.exit_after_phase)

    def _close_bag(self) -> None:
        try:
            self.recorder.close()
        except Exception as exc:  # noqa: BLE001 - report, keep stopping
            print(f'[launch] recorder close failed: {exc}', file=sys.stderr)

    def _close_viewers(self) -> None:
        for viewer in self._viewers:
            try:
                viewer.close()
            except Exception as exc:  # noqa: BLE001 - report, keep stopping
                print(f'[launch] viewer close failed: {exc}', file=sys.stderr)

    def _destroy_nodes(self) -> None:
        for n in self._nodes:  # before the tmpdir goes: a simulator writes its stats file there
            try:
                n.destroy_node()
            except Exception:  # noqa: BLE001
                pass

    def hurry(self, signum: int) -> None:
        """Hurry the stop (a signal came during it): kill the children now, wait no more.

        Called from the signal handler (:class:`StopSignals`); the stop goes on, hurried.
        """
        if self.hurried is None:
            self.hurried = signum
        if self.supervisor is not None:
            self.supervisor.kill()

    def _drain(self, quiet_s: float = 0.3, limit_s: float = 5.0, sim_wait_s: float = 1.5) -> None:
        """Spin until the graph is quiet and the recorder holds all that is known to be sent.

        Quiet: the simulator has exited and nothing new arrived for ``quiet_s``; known to be
        sent: ``GraphRecorder.behind``. The simulator process (it publishes nothing more) is
        waited for at most ``sim_wait_s``; at most ``limit_s`` in all (a message a reliable
        writer has to resend can take a heartbeat period to arrive).
        """
        if self.executor is None or self.monitor is None:
            return
        monitor, sup = self.monitor, self.supervisor

        def seen() -> int:
            n = sum(monitor.counts.values())
            return n + (sum(self.recorder.counts().values()) if self.recorder is not None else 0)

        def sim_running() -> bool:
            return sup is not None and sup.running('simulator')
        exited_steps: list[int | None] = []  # its published steps, read once it has exited

        def behind() -> bool:
            if not exited_steps:
                exited_steps.append(self._published_steps())
            return self.recorder is not None and bool(self.recorder.behind(
                monitor.counts, exited_steps[0], self.failed_topics()))
        end = time.monotonic() + limit_s
        last, last_change = seen(), time.monotonic()
        try:
            sim_end = time.monotonic() + sim_wait_s
            while time.monotonic() < end and (
                    time.monotonic() - last_change < quiet_s
                    or (sim_running() and time.monotonic() < sim_end)
                    or (not sim_running() and behind())):
                self.executor.spin_once(timeout_sec=0.05)
                now = seen()
                if now != last:
                    last, last_change = now, time.monotonic()
        except KeyboardInterrupt:
            pass
        except Exception as exc:  # noqa: BLE001 - a crashing callback must not stop the stop
            print(f'[launch] while draining: {type(exc).__name__}: {exc}', file=sys.stderr)



class StopSignals:
    """SIGINT/SIGTERM for the runs of one process (main thread): the run always ends.

    * While the runs go on, a signal ends each of them (``stop_signal``: exit 130 or 143),
      cleanly: children stopped, bag closed, summary written.
    * During a stop, a signal hurries it (:meth:`GraphStop.hurry`): the children are killed,
      the phase in progress is cut short (:class:`StopInterrupted`; never the bag's close),
      nothing more is waited for.
    * A signal while hurried exits the process at once (``os._exit``) with the signal's code
      (during the bag's close: as soon as the bag is closed).
    """

    SIGNALS = (signal.SIGINT, signal.SIGTERM)

    def __init__(self, runs: Sequence[GraphStop]) -> None:
        self.runs = list(runs)
        self.old: dict[int, Any] = {}
        # numbers the signals that come during a stop; next() is atomic, so a handler that
        # runs nested in another (a signal right after a signal) still gets its own number
        self._in_stop = itertools.count(1)

    def install(self) -> None:
        """Take SIGINT and SIGTERM (the previous handlers are kept for :meth:`restore`)."""
        for sig in self.SIGNALS:
            self.old[sig] = signal.getsignal(sig)
            signal.signal(sig, self)

    def restore(self) -> None:
        """Give the signals back to their previous handlers."""
        for sig, handler in self.old.items():
            signal.signal(sig, handler)
        self.old.clear()

    def __call__(self, signum: int, _frame: Any) -> None:
        """Handle SIGINT/SIGTERM (see the class docstring)."""
        stopping = [r for r in self.runs if r.stopping]
        if not stopping:
            for run in self.runs:
                run.stop_signal.append(signum)
            return
        nth = next(self._in_stop)
        name = signal.Signals(signum).name
        if nth > 1:
            code = EXIT_CODES[interrupted_kind(signum)]
            closing = [r for r in stopping if r.phase == 'close bag']
            if closing:  # the bag's close is never cut: exit as soon as it is done
                print(f'[launch] {name} again during the stop: exiting once the bag is closed',
                      file=sys.stderr, flush=True)
                closing[0].exit_after_phase = code
                if closing[0].phase == 'close bag':
                    return
            print(f'[launch] {name} again during the stop: exiting now', file=sys.stderr,
                  flush=True)
            os._exit(code)
        for run in self.runs:  # the state first, then the words
            run.hurry(signum)
        print(f'[launch] {name} during the stop: children killed, nothing more waited for '
              f'({name} again exits at once)', file=sys.stderr, flush=True)
        for run in stopping:
            if run.interruptible:
                run.interruptible = False  # once per phase
                raise StopInterrupted(name)

