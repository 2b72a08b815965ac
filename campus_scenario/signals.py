"""Ending a run cleanly on SIGINT (Ctrl-C), SIGTERM and SIGHUP.

While :func:`graceful_stop` is active, each of the three signals only *records* the request
(:class:`StopRequest`); nothing is raised into libsumo or into a half-written file. The
co-simulation loop checks the request once per step and ends the simulation there; what exists
is then estimated and written with ``completed = false``. A request made before the loop
starts ends it at its first step; one made while the outputs are being written is honoured
after they are complete. The exit code is 128 + the signal number (130 for SIGINT, 143 for
SIGTERM, 129 for SIGHUP), as shells report a process ended by that signal.
"""

from __future__ import annotations

import signal
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass

#: The signals that end a run cleanly (SIGHUP: the terminal went away).
STOP_SIGNALS: tuple[signal.Signals, ...] = (signal.SIGINT, signal.SIGTERM, signal.SIGHUP)


@dataclass
class StopRequest:
    """Whether (and by which signal) the run was asked to stop."""

    signum: int = 0

    @property
    def requested(self) -> bool:
        return self.signum != 0

    @property
    def exit_code(self) -> int:
        """128 + the signal number (0 when no stop was requested)."""
        return 128 + self.signum if self.signum else 0

    @property
    def name(self) -> str:
        return signal.Signals(self.signum).name if self.signum else ""


@contextmanager
def graceful_stop() -> Iterator[StopRequest]:
    """Record SIGINT, SIGTERM and SIGHUP in a :class:`StopRequest` while active.

    The previous handlers come back on exit. Outside the main thread (where Python cannot set
    handlers) the request simply never fires.
    """
    req = StopRequest()

    def handler(signum: int, frame: object) -> None:
        if not req.signum:
            req.signum = signum

    saved = {}
    try:
        for sig in STOP_SIGNALS:
            saved[sig] = signal.signal(sig, handler)
    except ValueError:  # not the main thread
        pass
    try:
        yield req
    finally:
        for sig, old in saved.items():
            signal.signal(sig, old)
