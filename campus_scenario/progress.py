"""A one-line progress bar with ETA on stderr, for long simulations and batches of runs."""

from __future__ import annotations

import sys
import time


class Progress:
    """A one-line progress bar with ETA on stderr (silent when not a TTY or quiet).

    Parameters
    ----------
    label : str
        Text before the bar.
    enabled : bool, optional
        Draw the bar (default: when stderr is a terminal).
    min_interval_s : float
        Least wall time between two redraws (s); the last call always draws.
    """

    def __init__(self, label: str, enabled: bool | None = None, min_interval_s: float = 0.5):
        self.label = label
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self.t0 = time.perf_counter()
        self._last = 0.0
        self.min_interval_s = min_interval_s

    def __call__(self, done: float, total: float) -> None:
        """Show ``done`` of ``total`` (any unit, e.g. simulated s)."""
        if not self.enabled:
            return
        now = time.perf_counter()
        if now - self._last < self.min_interval_s and done < total:
            return
        self._last = now
        frac = min(1.0, done / total) if total > 0 else 1.0
        el = now - self.t0
        eta = el * (1 - frac) / frac if frac > 0 else float("nan")
        bar = "#" * int(30 * frac)
        sys.stderr.write(f"\r{self.label} [{bar:<30}] {100 * frac:5.1f}%  "
                         f"elapsed {el:5.0f} s  eta {eta:5.0f} s")
        sys.stderr.flush()

    def close(self) -> None:
        """End the bar's line."""
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()
