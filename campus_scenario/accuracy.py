"""How close estimates come to the truth: the statistics of a run's headline and of the
experiments' tables."""

from __future__ import annotations

import numpy as np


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
