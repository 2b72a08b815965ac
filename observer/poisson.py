r"""Poisson rate MLE and its confidence intervals (paper eqs. 4-6 and alternatives).

Rates are in 1/s inside the package; callers convert to per minute at the edge.

With N counts in exposure T the MLE is N / T and an interval for the mean mu = lambda T,
divided by T, is an interval for lambda. The methods (Brown, Cai & DasGupta 2003, Ann.
Statist. 31(1) 160-201, and Garwood 1936, Biometrika 28 437-442), each a rule class below
(:class:`Garwood`, :class:`Jeffreys`, :class:`MidP`, :class:`Score`) registered by its name
in :data:`observer.interval_rules.INTERVAL_RULES`:

``"garwood"`` (the paper's, exact central)
    lower = G^-1(alpha/2; N), upper = G^-1(1 - alpha/2; N + 1), G^-1(p; a) the quantile of
    the unit-scale gamma with shape a (= chi2(2a) / 2). Coverage >= 1 - alpha for every mu,
    so it over-covers on average.
``"jeffreys"``
    The equal-tailed posterior interval under the Jeffreys prior mu^(-1/2):
    lower = G^-1(alpha/2; N + 1/2) (0 at N = 0), upper = G^-1(1 - alpha/2; N + 1/2).
``"midp"`` (Lancaster's mid-p)
    The exact interval with half the probability of the observed count:
    P(X > N) + P(X = N)/2 = alpha/2 at the lower bound, P(X < N) + P(X = N)/2 = alpha/2 at
    the upper. With P(X >= N) = P(N, mu) (regularised lower incomplete gamma), both are
    h(mu) = [P(N, mu) + P(N + 1, mu)] / 2 = alpha/2 resp. 1 - alpha/2; h increases in mu
    and the root lies between the roots of its two terms, so bisection on that bracket is
    exact to machine precision. At N = 0: lower 0, upper -ln(alpha).
``"score"`` (Wilson-type)
    The mu with (N - mu)^2 / mu = z^2, z the standard normal 1 - alpha/2 quantile:
    N + z^2/2 -/+ z sqrt(N + z^2/4).

Every formula is continuous in N, so it also serves the quasi-Poisson interval of
over-dispersed counts (N / phi counts in T / phi; :mod:`observer.dispersion`).
"""

from __future__ import annotations

import numpy as np
from scipy import special

from observer.interval_rules import IntervalRule, interval_rule


def poisson_rate_interval(
    count: np.ndarray | float,
    exposure_s: np.ndarray | float,
    confidence: float = 0.9,
    method: str | IntervalRule = "garwood",
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Poisson rate MLE ``N/T`` and a confidence interval, vectorised.

    Parameters
    ----------
    count : array_like of float, shape (L,) or scalar
        Total counts ``N_c`` (>= 0; non-integer for quasi-Poisson counts).
    exposure_s : array_like of float, same shape
        Total exposures ``T_c`` (s, >= 0). Where it is 0 the rate and bounds are NaN.
    confidence : float
        Two-sided confidence level ``1 - alpha`` in (0, 1).
    method : str or IntervalRule
        A name of :data:`observer.interval_rules.INTERVAL_RULES` (the built-ins
        ``"garwood"``, ``"jeffreys"``, ``"midp"``, ``"score"``: see the module docstring;
        ``"garwood"`` is the paper's eqs. 5-6) or a rule object.

    Returns
    -------
    rate, lower, upper : ndarray of float, same shape as the broadcast inputs
        In 1/s.

    Examples
    --------
    N = 5 in T = 10 min: the 90% Garwood interval is [0.197, 1.051] per min and the 95%
    one [0.162, 1.167] per min (Garwood's table: N in [1.970, 10.513] and [1.623, 11.668]).

    >>> r, lo, hi = poisson_rate_interval(5, 600.0, 0.95)
    >>> round(float(lo) * 60, 3), round(float(hi) * 60, 3)
    (0.162, 1.167)
    """
    if not 0.0 < confidence < 1.0:
        raise ValueError(f"confidence must be in (0, 1), got {confidence}")
    rule = interval_rule(method)
    n = np.asarray(count, dtype=float)
    t = np.asarray(exposure_s, dtype=float)
    n, t = np.broadcast_arrays(n, t)
    if np.any(n < 0) or np.any(t < 0):
        raise ValueError("count and exposure_s must be >= 0")
    alpha = 1.0 - confidence
    ok = t > 0
    lo_q, hi_q = mean_interval(n, alpha, rule)
    with np.errstate(divide="ignore", invalid="ignore"):
        safe_t = np.where(ok, t, 1.0)
        rate = np.where(ok, n / safe_t, np.nan)
        lower = np.where(ok, lo_q / safe_t, np.nan)
        upper = np.where(ok, hi_q / safe_t, np.nan)
    return rate, lower, upper


def mean_interval(n: np.ndarray, alpha: float, method: str | IntervalRule
                  ) -> tuple[np.ndarray, np.ndarray]:
    """Interval for the Poisson mean given ``n`` counts (see the module docstring)."""
    lo, hi = interval_rule(method).mean_interval(np.asarray(n, dtype=float), alpha)
    return np.asarray(lo, float), np.asarray(hi, float)


class Garwood:
    """The paper's exact central interval (eqs. 5-6)."""

    def mean_interval(self, n: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
        pos = n > 0
        lo = np.where(pos, _gamma_ppf(alpha / 2.0, np.maximum(n, 1e-300)), 0.0)
        return lo, _gamma_ppf(1.0 - alpha / 2.0, n + 1.0)

    def confidence_distribution(self, n: np.ndarray, mu: np.ndarray, upper: bool
                                ) -> np.ndarray:
        # P(N, mu) = Pr[X >= N] for the lower bound, P(N + 1, mu) = Pr[X > N] for the upper
        return special.gammainc(n + 1.0 if upper else n, mu)


class Jeffreys:
    """Equal-tailed posterior interval under the Jeffreys prior mu^(-1/2)."""

    def mean_interval(self, n: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
        lo = np.where(n > 0, _gamma_ppf(alpha / 2.0, n + 0.5), 0.0)
        return lo, _gamma_ppf(1.0 - alpha / 2.0, n + 0.5)

    def confidence_distribution(self, n: np.ndarray, mu: np.ndarray, upper: bool
                                ) -> np.ndarray:
        return special.gammainc(n + 0.5, mu)  # the posterior CDF of mu


class MidP:
    """Lancaster's mid-p exact interval."""

    def mean_interval(self, n: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
        pos = n > 0
        safe = np.maximum(n, 1e-300)
        lo = np.where(pos, _midp_root(safe, alpha / 2.0), 0.0)
        hi = np.where(pos, _midp_root(safe, 1.0 - alpha / 2.0), -np.log(alpha))
        return lo, hi

    def confidence_distribution(self, n: np.ndarray, mu: np.ndarray, upper: bool
                                ) -> np.ndarray:
        # P(0, mu) = 1 for mu > 0: Pr[X >= 0]
        p0 = np.where(n > 0, special.gammainc(np.maximum(n, 1e-300), mu), 1.0)
        return 0.5 * (p0 + special.gammainc(n + 1.0, mu))


class Score:
    """Wilson-type score interval."""

    def mean_interval(self, n: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
        z = float(special.ndtri(1.0 - alpha / 2.0))
        c = z * np.sqrt(n + z * z / 4.0)
        return np.maximum(n + z * z / 2.0 - c, 0.0), n + z * z / 2.0 + c

    def confidence_distribution(self, n: np.ndarray, mu: np.ndarray, upper: bool
                                ) -> np.ndarray:
        return special.ndtr((mu - n) / np.sqrt(mu))


def _gamma_ppf(p: float, a: np.ndarray) -> np.ndarray:
    """Quantile p of the unit-scale gamma with shape a (what scipy.stats.gamma.ppf computes,
    without importing scipy.stats)."""
    return np.asarray(special.gammaincinv(a, p), float)


def _midp_root(n: np.ndarray, p: float, iterations: int = 80) -> np.ndarray:
    """mu with [P(n, mu) + P(n + 1, mu)] / 2 = p, by bisection (n > 0)."""
    a = _gamma_ppf(p, n)
    b = _gamma_ppf(p, n + 1.0)
    for _ in range(iterations):
        m = 0.5 * (a + b)
        h = 0.5 * (special.gammainc(n, m) + special.gammainc(n + 1.0, m))
        below = h < p
        a = np.where(below, m, a)
        b = np.where(below, b, m)
    return 0.5 * (a + b)
