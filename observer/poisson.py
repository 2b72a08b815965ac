"""Poisson rate MLE and its exact (Garwood) confidence interval (paper eqs. 4-6).

Rates are in 1/s inside the package; callers convert to per minute at the edge.
"""

from __future__ import annotations

import numpy as np
from scipy import stats


def poisson_rate_interval(
    count: np.ndarray | float,
    exposure_s: np.ndarray | float,
    confidence: float = 0.9,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Poisson rate MLE ``N/T`` and the exact central interval, vectorised.

    ``lower = chi2.ppf(alpha/2, 2N) / (2T)``, ``upper = chi2.ppf(1 - alpha/2, 2N + 2) / (2T)``
    (paper eqs. 5-6), computed as gamma quantiles. At ``N = 0`` the lower bound is 0.

    Parameters
    ----------
    count : array_like of int, shape (L,) or scalar
        Total counts ``N_c`` (>= 0).
    exposure_s : array_like of float, same shape
        Total exposures ``T_c`` (s, >= 0). Where it is 0 the rate and bounds are NaN.
    confidence : float
        Two-sided confidence level ``1 - alpha`` in (0, 1).

    Returns
    -------
    rate, lower, upper : ndarray of float, same shape as the broadcast inputs
        In 1/s.

    Examples
    --------
    N = 5 in T = 10 min: the 90% interval is [0.197, 1.051] per min and the 95% one
    [0.162, 1.167] per min (Garwood's table: N in [1.970, 10.513] and [1.623, 11.668]).

    >>> r, lo, hi = poisson_rate_interval(5, 600.0, 0.95)
    >>> round(float(lo) * 60, 3), round(float(hi) * 60, 3)
    (0.162, 1.167)
    """
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    n = np.asarray(count, dtype=float)
    t = np.asarray(exposure_s, dtype=float)
    n, t = np.broadcast_arrays(n, t)
    if np.any(n < 0) or np.any(t < 0):
        raise ValueError("count and exposure_s must be >= 0")
    alpha = 1.0 - confidence
    ok = t > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        safe_t = np.where(ok, t, 1.0)
        rate = np.where(ok, n / safe_t, np.nan)
        lo_q = np.where(n > 0, stats.gamma.ppf(alpha / 2.0, np.maximum(n, 1e-300)), 0.0)
        hi_q = stats.gamma.ppf(1.0 - alpha / 2.0, n + 1.0)
        lower = np.where(ok, lo_q / safe_t, np.nan)
        upper = np.where(ok, hi_q / safe_t, np.nan)
    return rate, lower, upper
