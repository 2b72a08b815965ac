r"""Arrival rates corrected for what the perception misses.

Model
-----
A walker on an observed stretch at an observation instant enters the count only if the
perception has a track of it there. Assumption: every such walker is tracked independently
of the others and of the arrival process, with one probability ``p`` for the whole network
(walkers in groups, at the edge of the sector or behind others are missed more often, so
``p`` is an average over the walkers a calibration saw). Independent thinning of a Poisson
process is a Poisson process of rate ``lambda p``, so a link's count in exposure ``T`` is

.. math:: N \sim \mathrm{Poisson}(\lambda p T).

A calibration (a run or a labelled log where the truth is known) tracked ``h`` (HITS) of
``n`` (TOTAL) true walkers, ``h ~ Binomial(n, p)``, independent of ``N``. Under the Jeffreys
prior the posterior of ``p`` is ``Beta(h + 1/2, n - h + 1/2)``.

Estimate
    ``lambda_hat = N / (T p_hat)`` with ``p_hat = h / n``: the maximum-likelihood estimate of
    ``lambda`` from the joint likelihood of ``N`` and ``h`` (invariance of the MLE).

Interval
    Each interval of :mod:`observer.poisson` inverts a *confidence distribution* of the mean
    ``mu = lambda p T``, a function ``C(mu)`` increasing from 0 to 1 (``P(a, mu)`` the
    regularised lower incomplete gamma, ``Phi`` the standard normal CDF):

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

import math
import re
from dataclasses import dataclass
from typing import Any

import numpy as np

from observer.errors import ObserverInputError

#: Gauss-Hermite nodes of the integral over p. Relative error of the bounds against adaptive
#: quadrature of the Jeffreys posterior: below 1e-13 for 214/237 and 5/5, 4e-10 / 6e-4 for
#: 3/10 (lower / upper bound at 50 counts): calibrations of a handful of walkers only.
NODES = 64
#: Bisection steps on log x (the bracket's log-width halves each step).
ITERATIONS = 64

_FORM = re.compile(r"^\s*(-?\d+)\s*/\s*(-?\d+)\s*$")


@dataclass(frozen=True)
class Detection:
    """A detection calibration: the perception tracked ``hits`` of ``total`` true walkers.

    Attributes
    ----------
    hits : int
        True walkers the perception tracked (HITS, ``1 <= hits <= total``).
    total : int
        True walkers the calibration saw (TOTAL, >= 1).
    """

    hits: int
    total: int

    def __post_init__(self) -> None:
        for name in ("hits", "total"):
            v = getattr(self, name)
            if isinstance(v, bool) or not isinstance(v, int | np.integer):
                raise ObserverInputError(f"detection {name}: expected an integer, got {v!r}")
        if self.total < 1 or not 1 <= self.hits <= self.total:
            raise ObserverInputError(
                f"detection: expected HITS/TOTAL with 1 <= HITS <= TOTAL, got "
                f"{self.hits}/{self.total}")
        object.__setattr__(self, "hits", int(self.hits))
        object.__setattr__(self, "total", int(self.total))

    @classmethod
    def parse(cls, value: Any, where: str = "detection") -> Detection:
        """A calibration from ``"HITS/TOTAL"``, ``[HITS, TOTAL]``, ``{hits, total}`` or itself.

        Raises
        ------
        observer.errors.ObserverInputError
            One line naming ``where`` and what was expected.
        """
        if isinstance(value, Detection):
            return value
        expected = ("expected HITS/TOTAL, two integers with 1 <= HITS <= TOTAL "
                    "(e.g. 214/237)")
        pair: tuple[Any, Any] | None = None
        if isinstance(value, str):
            m = _FORM.match(value)
            if m:
                pair = (int(m.group(1)), int(m.group(2)))
        elif isinstance(value, list | tuple) and len(value) == 2:
            pair = (value[0], value[1])
        elif isinstance(value, dict) and set(value) == {"hits", "total"}:
            pair = (value["hits"], value["total"])
        if pair is None or not all(isinstance(v, int) and not isinstance(v, bool)
                                   for v in pair):
            raise ObserverInputError(f"{where}: {expected}, got {value!r}")
        h, n = pair
        if n < 1 or not 1 <= h <= n:
            raise ObserverInputError(f"{where}: {expected}, got {h}/{n}")
        return cls(h, n)

    @property
    def p(self) -> float:
        """Point estimate of the detection probability, ``hits / total``."""
        return self.hits / self.total

    @property
    def text(self) -> str:
        """``"HITS/TOTAL"``."""
        return f"{self.hits}/{self.total}"

    @property
    def posterior(self) -> tuple[float, float]:
        """Jeffreys posterior Beta(a, b) of p: ``(hits + 1/2, total - hits + 1/2)``."""
        return self.hits + 0.5, self.total - self.hits + 0.5

    def posterior_sd(self) -> float:
        """Posterior standard deviation of p."""
        a, b = self.posterior
        return math.sqrt(a * b / ((a + b) ** 2 * (a + b + 1.0)))


def beta_nodes(a: np.ndarray | float, b: np.ndarray | float, nodes: int = NODES
               ) -> tuple[np.ndarray, np.ndarray]:
    """Quadrature of the Beta(a, b) distribution: nodes ``p`` and weights ``w``.

    ``E[f(p)] ~ sum_k w_k f(p_k)`` with ``p = B^{-1}(Phi(z))``, ``z`` standard normal, by
    Gauss-Hermite quadrature in ``z``: ``p(z)`` is nearly linear for a calibration of many
    walkers (the Beta is nearly normal), so few nodes give machine precision there.
    ``a``, ``b`` broadcast; the outputs have their shape + (nodes,).
    """
    from scipy import special  # here: the config that holds a Detection stays light to import

    z, w = np.polynomial.hermite_e.hermegauss(nodes)
    u = special.ndtr(z)
    a = np.asarray(a, float)[..., None]
    b = np.asarray(b, float)[..., None]
    p = special.betaincinv(a, b, u)
    return p, np.broadcast_to(w / w.sum(), p.shape)


def _confidence_distribution(n: np.ndarray, mu: np.ndarray, method: str, upper: bool
                             ) -> np.ndarray:
    """``C(mu)`` of the module docstring for counts ``n`` (broadcast), lower or upper bound."""
    from scipy import special

    with np.errstate(divide="ignore", invalid="ignore"):
        if method == "garwood":
            a = n + 1.0 if upper else n
            return special.gammainc(a, mu)
        if method == "jeffreys":
            return special.gammainc(n + 0.5, mu)
        if method == "midp":
            # P(0, mu) = 1 for mu > 0: Pr[X >= 0]
            p0 = np.where(n > 0, special.gammainc(np.maximum(n, 1e-300), mu), 1.0)
            return 0.5 * (p0 + special.gammainc(n + 1.0, mu))
        if method == "score":
            return special.ndtr((mu - n) / np.sqrt(mu))
    raise ValueError(f"unknown interval method {method!r}")


def _solve(n: np.ndarray, target: float, start: np.ndarray, p: np.ndarray, w: np.ndarray,
           method: str, upper: bool, iterations: int) -> np.ndarray:
    """x with sum_k w_k C(x p_k) = target, in [start, start / min p_k] (start > 0)."""
    lo = np.log(start)
    hi = lo - np.log(p.min(axis=-1))
    nk = n[..., None]
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        h = (w * _confidence_distribution(nk, np.exp(mid)[..., None] * p, method,
                                          upper)).sum(axis=-1)
        below = h < target
        lo = np.where(below, mid, lo)
        hi = np.where(below, hi, mid)
    return np.exp(0.5 * (lo + hi))


def detected_mean_interval(n: np.ndarray, alpha: float, method: str, a: np.ndarray | float,
                           b: np.ndarray | float, nodes: int = NODES,
                           iterations: int = ITERATIONS) -> tuple[np.ndarray, np.ndarray]:
    """Interval for ``x = lambda T`` given ``n`` thinned counts and a Beta(a, b) posterior of p.

    Parameters
    ----------
    n : array_like of float
        Counts (>= 0; non-integer for quasi-Poisson counts).
    alpha : float
        1 - confidence.
    method : {"garwood", "jeffreys", "midp", "score"}
    a, b : array_like of float
        Posterior Beta parameters of p (broadcast with ``n``).
    nodes, iterations : int
        Quadrature nodes and bisection steps.

    Returns
    -------
    lower, upper : ndarray
        In counts (divide by the exposure for a rate).
    """
    from observer.poisson import mean_interval

    n = np.asarray(n, float)
    n, a, b = np.broadcast_arrays(n, np.asarray(a, float), np.asarray(b, float))
    shape = n.shape
    # each distinct (count, posterior) once: counts repeat across links and profile rows
    key = np.stack([n.ravel(), a.ravel(), b.ravel()], axis=1)
    uniq, inverse = np.unique(key, axis=0, return_inverse=True)
    nu, au, bu = uniq[:, 0], uniq[:, 1], uniq[:, 2]
    p, w = beta_nodes(au, bu, nodes)
    lo0, hi0 = mean_interval(nu, alpha, method)
    pos = lo0 > 0
    lo = np.where(pos, _solve(nu, alpha / 2.0, np.where(pos, lo0, 1.0), p, w, method, False,
                              iterations), 0.0)
    hi = _solve(nu, 1.0 - alpha / 2.0, hi0, p, w, method, True, iterations)
    inverse = inverse.ravel()
    return lo[inverse].reshape(shape), hi[inverse].reshape(shape)


def detected_rate_interval(
    count: np.ndarray | float,
    exposure_s: np.ndarray | float,
    confidence: float = 0.9,
    method: str = "garwood",
    detection: Detection | float | None = None,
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
    method : {"garwood", "jeffreys", "midp", "score"}
        The Poisson interval whose confidence distribution is averaged over p.
    detection : Detection, float or None
        A calibration (p uncertain, Jeffreys posterior); a float in (0, 1] is a known p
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
    from observer.poisson import poisson_rate_interval

    rate, lower, upper = poisson_rate_interval(count, exposure_s, confidence, method)
    if detection is None:
        return rate, lower, upper
    if not isinstance(detection, Detection):
        p0 = float(detection)
        if not 0.0 < p0 <= 1.0:
            raise ValueError(f"known detection probability must be in (0, 1], got {p0}")
        return rate / p0, lower / p0, upper / p0
    n = np.asarray(count, float)
    t = np.asarray(exposure_s, float)
    n, t = np.broadcast_arrays(n, t)
    a, b = detection.posterior
    lo_x, hi_x = detected_mean_interval(n, 1.0 - confidence, method, a, b)
    ok = t > 0
    with np.errstate(divide="ignore", invalid="ignore"):
        safe_t = np.where(ok, t, 1.0)
        lower = np.where(ok, lo_x / safe_t, np.nan)
        upper = np.where(ok, hi_x / safe_t, np.nan)
    return rate / detection.p, lower, upper


@dataclass(frozen=True)
class CalibrationCounts:
    """What a calibration against the truth found, window by accepted window.

    Attributes
    ----------
    hits : int
        Sum over the accepted windows of ``min(tracked, true)`` walkers: true walkers the
        tracks counted (HITS).
    total : int
        Sum over the accepted windows of the true walkers counted (TOTAL).
    surplus : int
        Sum of ``max(tracked - true, 0)``: counts the tracks made beyond the true walkers
        (false tracks, or a walker's track displaced into a neighbouring window).
    windows : int
        Accepted windows compared.
    """

    hits: int
    total: int
    surplus: int
    windows: int

    @property
    def detection(self) -> Detection:
        """The calibration as :class:`Detection` (error when no true walker was counted)."""
        if self.total < 1 or self.hits < 1:
            raise ObserverInputError(f"detection calibration: {self.hits} of {self.total} "
                                     "true walkers tracked; expected at least one of each")
        return Detection(self.hits, self.total)

    def as_dict(self) -> dict[str, Any]:
        """Plain data (summary.json): hits, total, p, surplus, windows, text."""
        p = self.hits / self.total if self.total else float("nan")
        return {"hits": self.hits, "total": self.total, "p": p, "surplus": self.surplus,
                "windows": self.windows, "text": f"{self.hits}/{self.total}"}


def calibrate_detection(network: Any, tracks: Any, truth_tracks: Any, poses: Any,
                        config: Any = None, geometry: Any = None) -> CalibrationCounts:
    """HITS/TOTAL of a perception measured against the true walkers, by the observer's rule.

    The moving observer counts walkers per window (a stretch of a link at an observation
    instant), so its detection probability is the fraction of the true walkers it would count
    there that the perception's tracks let it count. Both logs are put through the same
    windows of the same poses: TOTAL is the true walkers of the windows the truth accepts
    (its independence rule), HITS the part of them the tracks count (per window, at most the
    true number). Tracks carry no person ids, so a window's hits are counts, not identities.

    Parameters
    ----------
    network : PedestrianNetwork
    tracks : DataFrame
        The perception's tracks (the format of :func:`observer.estimate.estimate_from_logs`).
    truth_tracks : DataFrame
        The true walkers' positions in the same format (ids need not match the tracks').
    poses : DataFrame
    config : ObserverConfig, optional
        The estimator's (its ``detection`` is ignored).
    geometry : LinkGeometry, optional

    Returns
    -------
    CalibrationCounts
    """
    import pandas as pd

    from observer.estimate import MovingObserver

    def solved(df: Any, name: str) -> tuple[Any, Any]:
        obs = MovingObserver(network, config, geometry=geometry)
        obs._feed(df, poses, np.inf, name, "poses", require_poses=True)
        return obs._solve()

    cand_t, sol_t = solved(truth_tracks, "truth tracks")
    cand_f, _ = solved(tracks, "tracks")
    wt, wf = cand_t.windows, cand_f.windows
    vt = np.array(cand_t.vehicle_ids, dtype=object)
    vf = np.array(cand_f.vehicle_ids, dtype=object)
    acc = sol_t.accepted
    left = pd.DataFrame({"t": wt.t_s[acc], "v": vt[wt.vehicle[acc]], "link": wt.link[acc],
                         "x2": wt.x2_m[acc], "x1": wt.x1_m[acc], "n_true": wt.n[acc]})
    right = pd.DataFrame({"t": wf.t_s, "v": vf[wf.vehicle] if len(wf) else vf[:0],
                          "link": wf.link, "x2": wf.x2_m, "x1": wf.x1_m, "n_track": wf.n})
    m = left.merge(right, on=["t", "v", "link", "x2", "x1"], how="left")
    n_track = m["n_track"].fillna(0).to_numpy(np.int64)
    n_true = m["n_true"].to_numpy(np.int64)
    return CalibrationCounts(int(np.minimum(n_track, n_true).sum()), int(n_true.sum()),
                             int(np.maximum(n_track - n_true, 0).sum()), len(m))
