"""Writing run outputs: atomic files, the three-method estimates table, progress on stderr."""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path
from typing import Any

import numpy as np
import pandas as pd

from observer.estimate import ESTIMATE_COLUMNS
from observer.io import FLOAT_FORMAT, atomic_write, write_csv
from observer.poisson import poisson_rate_interval

__all__ = ["ESTIMATE_COLUMNS", "FLOAT_FORMAT", "Progress", "atomic_write", "estimate_stats",
           "method_rows", "write_csv", "write_json"]


def write_json(obj: Any, path: Path) -> None:
    """Atomically write JSON (sorted keys, 2-space indent)."""
    text = json.dumps(obj, indent=2, sort_keys=True, default=_json_default) + "\n"
    atomic_write(path, lambda p: p.write_text(text))


def _json_default(o: Any) -> Any:
    if isinstance(o, np.integer):
        return int(o)
    if isinstance(o, np.floating):
        return float(o)
    if isinstance(o, np.ndarray):
        return o.tolist()
    if isinstance(o, Path):
        return str(o)
    raise TypeError(type(o).__name__)


def method_rows(net_links: list, method: str, count: np.ndarray, exposure_s: np.ndarray,
                confidence: float, rate_per_s: np.ndarray | None = None,
                observations: np.ndarray | None = None) -> pd.DataFrame:
    """estimates.csv rows of one method for every link.

    Parameters
    ----------
    net_links : list of Link
        In network order.
    method : str
        ``stationary_counter`` or ``ground_truth``.
    count, exposure_s : ndarray, shape (L,)
    confidence : float
    rate_per_s : ndarray, optional
        Given for ground truth: the configured rate (lower/upper then empty).
    """
    if rate_per_s is None:
        r, lo, hi = poisson_rate_interval(count, exposure_s, confidence)
        r, lo, hi = r * 60, lo * 60, hi * 60
    else:
        r = rate_per_s * 60.0
        lo = hi = np.full(len(r), np.nan)
    return pd.DataFrame({
        "link": [lk.id for lk in net_links],
        "from_node": [lk.from_node for lk in net_links],
        "to_node": [lk.to_node for lk in net_links],
        "length_m": [lk.length_m for lk in net_links],
        "method": method,
        "rate_per_min": r, "lower_per_min": lo, "upper_per_min": hi,
        "count": np.asarray(count, dtype=np.int64), "exposure_s": exposure_s,
        "observations": observations if observations is not None
        else np.ones(len(net_links), dtype=np.int64),
    }, columns=list(ESTIMATE_COLUMNS))


def estimate_stats(rate: np.ndarray, lower: np.ndarray, upper: np.ndarray,
                   truth: np.ndarray) -> dict[str, float]:
    """Accuracy of estimates against the truth, over the rows that have an estimate.

    Parameters
    ----------
    rate, lower, upper : ndarray, shape (n,)
        Estimates and interval bounds (ped/min); NaN where nothing was observed.
    truth : ndarray, shape (n,)
        True rates (ped/min).

    Returns
    -------
    dict
        ``n`` (rows with an estimate), ``missing``, ``mean_estimate``, ``bias``,
        ``mean_ratio`` and its standard error ``ratio_se``, ``rmse``, ``coverage`` (fraction
        of intervals holding the truth) and ``mean_ci_width``; NaN where undefined.
    """
    r, lo, hi, t = (np.asarray(a, dtype=float) for a in (rate, lower, upper, truth))
    ok = np.isfinite(r)
    e, t, lo, hi = r[ok], t[ok], lo[ok], hi[ok]
    n = int(ok.sum())
    nan = float("nan")
    ratio = e / t
    return {
        "n": n, "missing": int((~ok).sum()),
        "mean_estimate": float(e.mean()) if n else nan,
        "bias": float((e - t).mean()) if n else nan,
        "mean_ratio": float(ratio.mean()) if n else nan,
        "ratio_se": float(ratio.std(ddof=1) / np.sqrt(n)) if n > 1 else nan,
        "rmse": float(np.sqrt(((e - t) ** 2).mean())) if n else nan,
        "coverage": float(((lo <= t) & (t <= hi)).mean()) if n else nan,
        "mean_ci_width": float((hi - lo).mean()) if n else nan,
    }


class Progress:
    """A one-line progress bar with ETA on stderr (silent when not a TTY or quiet)."""

    def __init__(self, label: str, enabled: bool | None = None, min_interval_s: float = 0.5):
        self.label = label
        self.enabled = sys.stderr.isatty() if enabled is None else enabled
        self.t0 = time.perf_counter()
        self._last = 0.0
        self.min_interval_s = min_interval_s

    def __call__(self, done: float, total: float) -> None:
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
        if self.enabled:
            sys.stderr.write("\n")
            sys.stderr.flush()
