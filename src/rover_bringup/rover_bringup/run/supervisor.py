"""The run's child processes: spawn environment, command lines, exits, stopping.

Every child (a graph node with ``--processes many``, the live view's marker node) is started
here, the same way:

* environment: the launcher's, plus the DDS discovery profile (:mod:`rover_bringup.dds`) and
  ``ROVER_PARENT_PID`` (the child dies with the launcher, even a SIGKILLed one:
  ``rover_common.ros.die_with_parent``);
* command: ``python -m MODULE --ros-args --params-file P -p node:k:=v ...``; in a namespace
  ``-r __ns:=NS`` and the use_sim_time clock remap, with the values written into a namespaced
  copy of the params file (a ``-p node:k:=v`` matches only ``/node``);
* its own session (a Ctrl-C in the terminal reaches the launcher alone, which stops the
  children in order).

:meth:`Supervisor.first_exit` names a child that has exited; :func:`stop_children` stops them
all: SIGCONT (a stopped child could not act), then SIGINT, SIGTERM and SIGKILL, a few seconds
apart, every child reaped.
"""
from __future__ import annotations

import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Iterable, Mapping, Sequence

import yaml

from rover_bringup.dds import discovery_env
from rover_common.ros import CLOCK_REMAP_ARGS, PARENT_PID_ENV


def spawn_env() -> dict[str, str]:
    """Return the environment of a child: os.environ, the discovery profile, the parent pid."""
    return {**os.environ, **discovery_env(), PARENT_PID_ENV: str(os.getpid())}


def describe_exit(returncode: int) -> str:
    """'exit code 1' or 'killed by SIGKILL' for a Popen return code."""
    if returncode < 0:
        try:
            return f'killed by {signal.Signals(-returncode).name}'
        except ValueError:
            return f'killed by signal {-returncode}'
    return f'exit code {returncode}'


def exit_signal(returncode: int) -> str | None:
    """Return the name of the signal that ended a child ('SIGKILL'), None for an exit."""
    if -returncode in {int(x) for x in signal.Signals}:
        return signal.Signals(-returncode).name
    return None


def format_ros_value(v: Any) -> str:
    """Return a value as a ``-p name:=value`` argument writes it."""
    if isinstance(v, bool):
        return 'true' if v else 'false'
    if isinstance(v, float):
        return repr(v)
    if isinstance(v, (list, tuple)):
        return '[' + ', '.join(format_ros_value(x) for x in v) + ']'
    return str(v)


@dataclass(frozen=True)
class ChildExit:
    """A child that has exited: its node name, return code and the words for it."""

    name: str
    returncode: int

    @property
    def description(self) -> str:
        """'exit code 1' or 'killed by SIGKILL'."""
        return describe_exit(self.returncode)

    @property
    def signal(self) -> str | None:
        """The name of the signal that killed it, None for an exit."""
        return exit_signal(self.returncode)


class Supervisor:
    """Starts, watches and stops the child processes of one run.

    Owns the run's temporary directory (named by the launcher's pid, so that what a SIGKILLed
    launcher leaves can be found), where the namespaced params files and the simulator's
    statistics go; :meth:`close` removes it.
    """

    def __init__(self, *, params: str, namespace: str = '/') -> None:
        self.params = str(params)
        self.namespace = namespace
        self.tmpdir = tempfile.mkdtemp(prefix=f'rover_launch_{os.getpid()}_')
        self.children: list[tuple[str, subprocess.Popen[bytes]]] = []
        # A namespace moves every node (`-r __ns:=NS`), and the use_sim_time clock follows
        # the rover's own clock topic (`-r /clock:=clock` -> NS/clock). The params file's node
        # sections ('simulator:') match only '/simulator', so a namespaced copy is written.
        self.ros_args: list[str] = []
        self.params_file = self.params
        if namespace != '/':
            self.ros_args = ['-r', f'__ns:={namespace}', *CLOCK_REMAP_ARGS]
            self.params_file = self.namespaced_params_file('graph')

    def path(self, name: str) -> str:
        """Return a file name in the run's temporary directory."""
        return os.path.join(self.tmpdir, name)

    def context_args(self) -> list[str]:
        """Return the ROS arguments of the launcher's own context (its in-process nodes)."""
        return ['--ros-args', '--params-file', self.params_file, *self.ros_args]

    def namespaced_params_file(self, tag: str,
                               extra: Mapping[str, Mapping[str, Any]] | None = None) -> str:
        """Return the params file with its node sections qualified by the namespace.

        'simulator:' -> '/rover1/simulator:' ('/**' kept), ``extra`` values merged into their
        node's section.
        """
        data = yaml.safe_load(Path(self.params).read_text()) or {}
        out: dict[str, Any] = {}
        for key, section in data.items():
            out[key if str(key).startswith('/') else f'{self.namespace}/{key}'] = section
        for node, values in (extra or {}).items():
            section = out.setdefault(f'{self.namespace}/{node}', {})
            params = section.setdefault('ros__parameters', {})
            params.update({k: list(v) if isinstance(v, tuple) else v for k, v in values.items()})
        path = self.path(f'params_{tag}.yaml')
        Path(path).write_text(yaml.safe_dump(out, sort_keys=False))
        return path

    def command(self, module: str, name: str, values: Mapping[str, Any]) -> list[str]:
        """Return the command line of the child process running node ``name`` with ``values``."""
        cmd = [sys.executable, '-m', module, '--ros-args']
        if self.namespace == '/':
            cmd += ['--params-file', self.params]
            for k, v in values.items():
                # node-qualified: a bare `-p k:=v` is a /** wildcard and would lose to the
                # node's own section of the params file
                cmd += ['-p', f'{name}:{k}:={format_ros_value(v)}']
        else:
            cmd += ['--params-file', self.namespaced_params_file(name, {name: values})]
        return cmd + self.ros_args

    def spawn(self, name: str, module: str, values: Mapping[str, Any]) -> subprocess.Popen[bytes]:
        """Start node ``name`` (``python -m module``) with ``values``; it is supervised."""
        child = subprocess.Popen(self.command(module, name, values), env=spawn_env(),
                                 start_new_session=True)
        self.children.append((name, child))
        return child

    def running(self, name: str) -> bool:
        """Tell whether the child running node ``name`` is still up."""
        return any(n == name and c.poll() is None for n, c in self.children)

    def first_exit(self) -> ChildExit | None:
        """Return the first child (in start order) that has exited, None while all run."""
        for name, child in self.children:
            if child.poll() is not None:
                return ChildExit(name, child.returncode)
        return None

    def interrupt(self, names: Iterable[str] | None = None) -> None:
        """SIGINT the running children (those running the nodes ``names``; None: all)."""
        wanted = None if names is None else set(names)
        for name, child in self.children:
            if (wanted is None or name in wanted) and child.poll() is None:
                try:
                    child.send_signal(signal.SIGINT)
                except ProcessLookupError:
                    pass

    def kill(self) -> None:
        """SIGKILL every running child now, without waiting (a hurried stop; reaped by stop)."""
        for _name, child in self.children:
            if child.poll() is None:
                try:
                    child.kill()
                except ProcessLookupError:
                    pass

    def stop(self, grace_s: float = 3.0) -> None:
        """Stop every child (:func:`stop_children`) and reap it."""
        stop_children([c for _, c in self.children], grace_s)

    def close(self) -> None:
        """Remove the run's temporary directory."""
        shutil.rmtree(self.tmpdir, ignore_errors=True)


def stop_children(children: Sequence[subprocess.Popen[bytes]], grace_s: float = 3.0) -> None:
    """SIGINT, then SIGTERM, then SIGKILL, ``grace_s`` apart; reap every child."""
    for c in children:  # a stopped (SIGSTOP) child could not act on SIGINT
        if c.poll() is None:
            try:
                c.send_signal(signal.SIGCONT)
            except ProcessLookupError:
                pass
    for sig in (signal.SIGINT, signal.SIGTERM, signal.SIGKILL):
        alive = [c for c in children if c.poll() is None]
        if not alive:
            return
        for c in alive:
            try:
                c.send_signal(sig)
            except ProcessLookupError:
                pass
        deadline = time.monotonic() + grace_s
        for c in alive:
            try:
                c.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                pass
