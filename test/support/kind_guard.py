"""Hold each test to its kind: a ``core`` test that starts a process or an rclpy context fails.

While a ``core`` test runs (its fixtures included), starting a subprocess or a
``multiprocessing`` process, or initialising an rclpy ``Context``, raises :class:`KindError`;
while a ``ros`` test runs, starting a process does. Helper programs that libraries start on
their own (matplotlib's ``fc-list``, ``ctypes``'s ``ldconfig``, ``platform``'s ``uname``) are
not the test's doing and are let through. A violation is also kept, so a test whose code
swallows the exception still fails (test/conftest.py checks after each test).
"""
from __future__ import annotations

import multiprocessing.process
import os
import shlex
import subprocess
from typing import Any

# Programs that libraries run by themselves to look something up.
LIBRARY_HELPERS = frozenset({'cc', 'fc-list', 'fc-match', 'gcc', 'ld', 'ldconfig', 'ldconfig.real',
                             'lsb_release', 'objdump', 'uname'})


class KindError(RuntimeError):
    """A test did what its kind (test/support/kinds.py) excludes."""


def _program(args: Any, shell: bool) -> str:
    """Return the name of the program a ``Popen(args, shell=shell)`` runs."""
    if isinstance(args, (str, bytes, os.PathLike)):
        text = os.fsdecode(args)
        words = shlex.split(text) if shell else [text]
    else:
        words = [os.fsdecode(a) for a in args]
    return os.path.basename(words[0]) if words else ''


class KindGuard:
    """The patches, and the test that runs now with its kind."""

    def __init__(self) -> None:
        self.test: str | None = None
        self.kind: str | None = None
        self.violations: dict[str, list[str]] = {}

    def enter(self, test: str, kind: str | None) -> None:
        """Hold the test ``test`` to ``kind`` until :meth:`leave` (None: to nothing)."""
        self.test, self.kind = test, kind

    def leave(self) -> None:
        """End the current test."""
        self.test = self.kind = None

    def _refuse(self, what: str, allowed_for: tuple[str, ...]) -> None:
        if self.kind is None or self.test is None or self.kind in allowed_for:
            return
        needs = allowed_for[0]
        message = (f'{self.test} is a {self.kind!r} test but {what}: give it the kind '
                   f'{needs!r} in test/support/kinds.py (TESTS or MODULES), or do without')
        self.violations.setdefault(self.test, []).append(message)
        raise KindError(message)

    def install(self) -> None:
        """Patch ``subprocess.Popen``, ``multiprocessing`` and rclpy's ``Context.init``."""
        guard = self
        popen_init = subprocess.Popen.__init__

        def init(self: subprocess.Popen[Any], args: Any, *a: Any, **kw: Any) -> None:
            program = _program(args, bool(kw.get('shell')))
            if program not in LIBRARY_HELPERS:
                guard._refuse(f'started a subprocess ({program})', ('process',))
            popen_init(self, args, *a, **kw)
        subprocess.Popen.__init__ = init  # type: ignore[method-assign]

        start = multiprocessing.process.BaseProcess.start

        def start_process(self: multiprocessing.process.BaseProcess) -> None:
            guard._refuse('started a multiprocessing process', ('process',))
            start(self)
        multiprocessing.process.BaseProcess.start = start_process  # type: ignore[method-assign]

        try:
            from rclpy.context import Context
        except ImportError:  # no rclpy: no DDS either
            return
        context_init = Context.init

        def init_context(self: Context, *a: Any, **kw: Any) -> None:
            guard._refuse('initialised an rclpy Context (DDS)', ('ros', 'process'))
            context_init(self, *a, **kw)
        Context.init = init_context  # type: ignore[method-assign]
