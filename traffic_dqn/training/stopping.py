"""Stopping a run on SIGINT (Ctrl-C) or SIGTERM without losing what it has learnt.

=========================  ======================================================================
the signal comes           what happens
=========================  ======================================================================
while the CLI starts       ``KeyboardInterrupt``: the command ends with one line (exit status
(torch importing)          130, 143 for SIGTERM)
while a run is set up      the run stops before its first step (a signal must not cut short the
(env, workers)             start of worker processes), removes a run folder it had just made,
                           and ends the same way
while training             the first asks the run to stop after the current step; it saves the
                           brain, logs, reward curve and drive picture and exits with status 0
while stopping, saving     one line saying so, and nothing is interrupted: a double Ctrl-C loses
                           nothing. Ctrl-\\ (SIGQUIT) or ``kill -9`` quit at once; every file is
                           written atomically, so the last save stays intact
=========================  ======================================================================

Collector worker processes start with both signals blocked (:func:`blocked_in_new_processes`):
a Ctrl-C in a terminal reaches the whole process group, and a worker that died of it made the
collector fail (``At least one process failed``) or, while it was starting, wait forever. The
main process stops its workers itself. Torch-free, so the CLI installs it before importing torch.
"""

from __future__ import annotations

import contextlib
import os
import signal
import threading
from collections.abc import Iterator

STOP_SIGNALS = (signal.SIGINT, signal.SIGTERM)


class StopSignals:
    """The process's SIGINT and SIGTERM handler; ``requested`` is the first signal that asked a
    run to stop (None before)."""

    def __init__(self) -> None:
        self.requested: signal.Signals | None = None
        self.raised: signal.Signals | None = None  # the signal behind a KeyboardInterrupt
        self.deferring = False  # True once a run is being set up (train())
        self._previous: dict[int, object] = {}

    def install(self) -> StopSignals:
        for signum in STOP_SIGNALS:
            self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def uninstall(self) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)
        self._previous.clear()

    def _handle(self, signum: int, frame) -> None:
        name = signal.Signals(signum).name
        if self.raised is not None:
            return  # already on its way out: a second KeyboardInterrupt would be a traceback
        if not self.deferring:
            self.raised = signal.Signals(signum)
            raise KeyboardInterrupt
        if self.requested is None:
            self.requested = signal.Signals(signum)
        else:  # os.write: print() here could re-enter a write the main code was doing
            os.write(2, f"\n{name}: still stopping and saving, please wait (Ctrl-\\ quits at "
                        f"once; the last save stays intact)\n".encode())


_installed: StopSignals | None = None


def install_stop_signals() -> StopSignals:
    """For the CLI: signals raise KeyboardInterrupt until a run is set up, then are deferred for
    the rest of the process (so that the pictures written after training are covered too)."""
    global _installed
    if threading.current_thread() is not threading.main_thread():
        return StopSignals()
    _installed = StopSignals().install()
    return _installed


def uninstall_stop_signals(exiting: bool = False) -> signal.Signals | None:
    """Put the previous handlers back; returns the signal that asked to stop (None: none did).

    After such a signal, ``exiting`` (the command-line program, about to exit) ignores both
    signals instead: the process is on its way out, and a second Ctrl-C must not end it with a
    traceback. A process that goes on (a test suite or a notebook that called the CLI's
    ``main``) gets its own handlers back and then the signal itself, once the run has saved: the
    stop was meant for it too (a SIGTERM ends a test suite, whatever test it was running)."""
    global _installed
    if _installed is None:
        return None
    stopping = _installed.raised or _installed.requested
    _installed.uninstall()
    _installed = None
    if stopping is not None:
        if exiting:
            for signum in STOP_SIGNALS:
                signal.signal(signum, signal.SIG_IGN)
        else:
            signal.raise_signal(stopping)
    return stopping


@contextlib.contextmanager
def stop_between_steps() -> Iterator[StopSignals]:
    """Within: SIGINT and SIGTERM set ``requested`` instead of interrupting.

    A KeyboardInterrupt in the middle of a gradient step can leave TorchRL's loss module with
    swapped parameters, and one in the middle of a save loses the picture being written; a run
    checks ``requested`` between steps instead. Signal handlers belong to the main thread: in
    another one this only yields an object that nothing sets.
    """
    if _installed is not None:
        _installed.deferring = True
        yield _installed
        return
    stop = StopSignals()
    stop.deferring = True
    if threading.current_thread() is not threading.main_thread():
        yield stop
        return
    stop.install()
    try:
        yield stop
    finally:
        stop.uninstall()
    if stop.requested is not None:  # the run has saved: now the caller's own handler has it
        signal.raise_signal(stop.requested)


@contextlib.contextmanager
def blocked_in_new_processes() -> Iterator[None]:
    """Processes started within inherit SIGINT and SIGTERM blocked (and keep them blocked:
    Python never unblocks a signal); this thread gets its pending ones on leaving."""
    previous = signal.pthread_sigmask(signal.SIG_BLOCK, STOP_SIGNALS)
    try:
        yield
    finally:
        signal.pthread_sigmask(signal.SIG_SETMASK, previous)
