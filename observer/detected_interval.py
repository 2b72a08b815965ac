r"""The interval of an arrival rate corrected for detection (:mod:`observer.detection`).

Interval
    Each interval rule (:mod:`observer.interval_rules`; the built-ins are in
    :mod:`observer.poisson`) inverts a *confidence distribution* of the mean
    ``mu = lambda p T``, a function ``C(mu)`` increasing from 0 to 1 that the rule gives
    (``IntervalRule.confidence_distribution``; ``P(a, mu)`` the regularised lower
    incomplete gamma, ``Phi`` the standard normal CDF):

    - ``garwood``: ``C_lo(mu) = P(N, mu)`` (= Pr[X >= N]) for the lower bound and
      ``C_hi(mu) = P(N + 1, mu)`` (= Pr[X > N]) for the upper;
    - ``jeffreys``: ``P(N + 1/2, mu)`` for both (the posterior CDF of ``mu``);
    - ``midp``: ``[P(N, mu) + P(N + 1, mu)] / 2`` for both;
    - ``score``: ``Phi((mu - N) / sqrt(mu))`` for both.

    With ``p`` known the bounds are ``mu_L / (p T)`` and ``mu_U / (p T)`` where
    ``C_lo(mu_L) = alpha / 2`` and ``C_hi(mu_U) = 1 - alpha / 2``. With ``p`` uncertain, write
    ``x = lambda T`` (so ``mu = x p``) and average the confidence distribution over the
    posterior of ``p``:

    .. math:: H(x) = \int_0^1 C(x p)\, \mathrm{Beta}(p; h + \tfrac12, n - h + \tfrac12)\, dp,

    which increases in ``x``; the bounds are ``x_L / T`` and ``x_U / T`` with
    ``H_lo(x_L) = alpha / 2`` and ``H_hi(x_U) = 1 - alpha / 2``. For ``jeffreys`` this is exact
    Bayes: ``H`` is the posterior CDF of ``lambda T = mu / p`` under independent Jeffreys
    priors on ``mu`` and ``p``, and the interval its equal-tailed credible interval. For the
    other methods it integrates the nuisance ``p`` out over its posterior (a hybrid
    Bayes-frequentist interval); its frequentist coverage is checked by simulation in the
    tests (thinned Poisson counts and binomial calibrations).

    Properties that follow: where ``p`` is a point mass at ``p0``, ``H(x) = C(x p0)`` and the
    bounds are the known-``p`` ones; ``p0 = 1`` is the uncorrected interval. As ``n`` grows
    with ``h / n -> p0`` the posterior concentrates at ``p0`` and the bounds converge to the
    known-``p`` ones. Since ``p <= 1``, ``H(x) <= C(x)``, so ``x_L >= mu_L`` and
    ``x_U >= mu_U``: the corrected bounds never fall below the uncorrected ones.

Numerics
    ``H(x) = E_z[C(x B^{-1}(Phi(z)))]`` with ``B^{-1}`` the Beta quantile function and ``z``
    standard normal, by Gauss-Hermite quadrature in ``z`` (:data:`NODES` nodes;
    deterministic, no sampling).
    With quadrature nodes ``p_k`` the quadrature sum is at least ``C(x min p_k)``, so the root
    lies in ``[mu_B, mu_B / min p_k]`` (``mu_B`` the uncorrected bound); bisection on
    ``log x`` there to machine precision.
"""

from __future__ import annotations

import numpy as np
from scipy import special

from observer.detection import Detection, RowDetection
from observer.interval_rules import IntervalRule, interval_rule
from observer.poisson import mean_interval, poisson_rate_interval

#: Gauss-Hermite nodes of the integral over p. Relative error of the bounds against adaptive
#: quadrature of the Jeffreys posterior: below 1e-13 for 214/237 and 5/5, 4e-10 / 6e-4 for
#: 3/10 (lower / upper bound at 50 counts): calibrations of a handful of walkers only.
NODES = 64
#: Bisection steps on log x (the bracket's log-width halves each step).
ITERATIONS = 64


def beta_nodes(a: np.ndarray | float, b: np.ndarray | float, nodes: int = NODES
               ) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature of the Beta(a, b) distribution: nodes ``p`` and weights ``w``.

    ``E[f(p)] ~ sum_k w_k f(p_k)`` with ``p = B^{-1}(Phi(z))``, ``z`` standard normal, by
    Gauss-Hermite quadrature in ``z``: ``p(z)`` is nearly linear for a calibration of many
    walkers (the Beta is nearly normal), so few nodes give machine precision there.
    ``a``, ``b`` broadcast; the outputs have their shape + (nodes,).
    """
    z, w = np.polynomial.hermite_e.hermegauss(nodes)
    u = special.ndtr(z)
    a = np.asarray(a, float)[..., None]
    b = np.asarray(b, float)[..., None]
    p = special.betaincinv(a, b, u)
    return p, np.broadcast_to(w / w.sum(), p.shape)


def _solve(n: np.ndarray, target: float, start: np.ndarray, p: np.ndarray, w: np.ndarray,
           rule: IntervalRule, upper: bool, iterations: int) -> np.ndarray:
    """x with sum_k w_k C(x p_k) = target, in [start, start / min p_k] (start > 0), C the
    rule's confidence distribution (module docstring)."""
    lo = np.log(start)
    hi = lo - np.log(p.min(axis=-1))
    nk = n[..., None]
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            c = rule.confidence_distribution(nk, np.exp(mid)[..., None] * p, upper)
        h = (w * c).sum(axis=-1)
        below = h < target
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    return np.exp(0.5 * (lo + hi))


def detected_mean_interval(n: np.ndarray, alpha: float, method: str | IntervalRule,
                           a: np.ndarray | float,
                           b: np.ndarray | float, nodes: int = NODES,
                           iterations: int = ITERATIONS) -> tuple[np.ndarray, np.ndarray]:
    """Interval for ``x = lambda T`` given ``n`` thinned counts and a Beta(a, b) posterior of p.

    Parameters
    ----------
    n : array_like of float
        Counts (>= 0; non-integer for quasi-Poisson counts).
    alpha : float
        1 - confidence.
    method : str or IntervalRule
        A name of :data:`observer.interval_rules.INTERVAL_RULES` or a rule object.
    a, b : array_like of float
        Posterior Beta parameters of p (broadcast with ``n``).
    nodes, iterations : int
        Quadrature nodes and bisection steps.

    Returns
    -------
    lower, upper : ndarray
        In counts (divide by the exposure for a rate).
    """
    rule = interval_rule(method)
    n = np.asarray(n, float)
    n, a, b = np.broadcast_arrays(n, np.asarray(a, float), np.asarray(b, float))
    shape = n.shape
    # each distinct (count, posterior) once: counts repeat across links and profile rows
    key = np.stack([n.ravel(), a.ravel(), b.ravel()], axis=1)
    uniq, inverse = np.unique(key, axis=0, return_inverse=True)
    nu, au, bu = uniq[:, 0], uniq[:, 1], uniq[:, 2]
    p, w = beta_nodes(au, bu, nodes)
    lo0, hi0 = mean_interval(nu, alpha, rule)
    pos = lo0 > 0
    lo = np.where(pos, _solve(nu, alpha / 2.0, np.where(pos, lo0, 1.0), p, w, rule, False,
                              iterations), 0.0)
    hi = _solve(nu, 1.0 - alpha / 2.0, hi0, p, w, rule, True, iterations)
    inverse = inverse.ravel()
    return lo[inverse].reshape(shape), hi[inverse].reshape(shape)


def detected_rate_interval(
    count: np.ndarray | float,
    exposure_s: np.ndarray | float,
    confidence: float = 0.9,
    method: str | IntervalRule = "garwood",
    detection: Detection | RowDetection | float | None = None,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Rate and interval of thinned Poisson counts, corrected for detection (module docstring).

    Parameters
    ----------
    count : array_like of float, shape (L,) or scalar
        Counts of tracked walkers (>= 0).
    exposure_s : array_like of float, same shape
        Exposures (s, >= 0); where 0 the rate and bounds are NaN.
    confidence : float
        Two-sided level in (0, 1).
    method : str or IntervalRule
        The Poisson interval (a name of :data:`observer.interval_rules.INTERVAL_RULES` or a
        rule object) whose confidence distribution is averaged over p.
    detection : Detection, RowDetection, float or None
        A calibration (p uncertain, Jeffreys posterior; a binned one counts as pooled here);
        per-row detections (:meth:`Detection.link_posterior`); a float in (0, 1] is a known p
        (bounds divided by it: 1.0 gives the uncorrected interval bit for bit); None: no
        correction (:func:`observer.poisson.poisson_rate_interval`).

    Returns
    -------
    rate, lower, upper : ndarray of float
        In 1/s.

    Examples
    --------
    Known p = 1 is the uncorrected interval; a calibration widens it:

    >>> r, lo, hi = detected_rate_interval(50, 600.0, 0.9, "jeffreys", Detection(214, 237))
    >>> round(float(r) * 60, 3), round(float(lo) * 60, 3), round(float(hi) * 60, 3)
    (5.537, 4.362, 6.982)
    """
    rule = interval_rule(method)
    rate, lower, upper = poisson_rate_interval(count, exposure_s, confidence, rule)
    if detection is None:
        return rate, lower, upper
    if not isinstance(detection, Detection | RowDetection):
        p0 = float(detection)
        if not 0.0 < p0 <= 1.0:
            raise ValueError(f"known detection probability must be in (0, 1], got {p0}")
        return rate / p0, lower / p0, upper / p0
    n = np.asarray(count, float)
    t = np.asarray(exposure_s, float)
    n, t = np.broadcast_arrays(n, t)
    if isinstance(detection, RowDetection):
        a, b, p_hat = detection.a, detection.b, detection.p
    else:
        (a, b), p_hat = detection.posterior, detection.p
    lo_x, hi_x = detected_mean_interval(n, 1.0 - confidence, rule, a, b)
    ok = t > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        safe_t = np.where(ok, t, 1.0)
        lower = np.where(ok, lo_x / safe_t, np.nan)
        upper = np.where(ok, hi_x / safe_t, np.nan)
    return rate / p_hat, lower, upper
