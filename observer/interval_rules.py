"""Interval rules: the confidence interval of a Poisson count's mean.

A rule gives two things of one interval method: its bounds for ``n`` counts
(:meth:`IntervalRule.mean_interval`) and its *confidence distribution* ``C(mu)``
(:meth:`IntervalRule.confidence_distribution`), which the detection correction averages
over the posterior of the detection probability (:mod:`observer.detected_interval`); one
object holds both so the corrected and the uncorrected interval can never be of two
different methods. The built-ins live in :mod:`observer.poisson` and are registered here by
reference, so this module imports none of them and :class:`observer.config.ObserverConfig`
reads the names for its ``interval`` choices. Adding a rule is one class and one line::

    from observer.interval_rules import INTERVAL_RULES

    @INTERVAL_RULES.register("wald")
    class Wald:
        \"\"\"n -/+ z sqrt(n).\"\"\"

        def mean_interval(self, n, alpha):
            z = scipy.special.ndtri(1 - alpha / 2)
            return np.maximum(n - z * np.sqrt(n), 0.0), n + z * np.sqrt(n)

        def confidence_distribution(self, n, mu, upper):
            return scipy.special.ndtr((mu - n) / np.sqrt(n))

and ``interval = "wald"`` (or ``campus-mod estimate --interval wald``).
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from campus_core.registry import Registry


class IntervalRule(Protocol):
    """An interval method for the mean ``mu`` of a Poisson count."""

    def mean_interval(self, n: np.ndarray, alpha: float) -> tuple[np.ndarray, np.ndarray]:
        """Bounds ``(lower, upper)`` for ``mu`` given ``n`` counts (array, >= 0; non-integer
        for quasi-Poisson counts), two-sided level ``1 - alpha``; same shape as ``n``."""
        ...

    def confidence_distribution(self, n: np.ndarray, mu: np.ndarray, upper: bool
                                ) -> np.ndarray:
        """``C(mu)``, increasing from 0 to 1 in ``mu``, whose ``alpha / 2`` root is the lower
        bound (``upper=False``) and ``1 - alpha / 2`` root the upper bound (``upper=True``)
        for ``n`` counts; ``n`` and ``mu`` broadcast."""
        ...


#: interval name -> rule class (instantiated without arguments)
INTERVAL_RULES: Registry[type[IntervalRule]] = Registry("interval method", group="interval_rules")
INTERVAL_RULES.register("garwood", "observer.poisson:Garwood",
                        summary="the paper's exact central interval (eqs. 5-6)")
INTERVAL_RULES.register("jeffreys", "observer.poisson:Jeffreys",
                        summary="equal-tailed posterior under the Jeffreys prior (default)")
INTERVAL_RULES.register("midp", "observer.poisson:MidP",
                        summary="Lancaster's mid-p exact interval")
INTERVAL_RULES.register("score", "observer.poisson:Score",
                        summary="Wilson-type score interval")


def interval_rule(method: str | IntervalRule) -> IntervalRule:
    """The rule registered as ``method`` (a rule object is returned as it is).

    Raises
    ------
    campus_core.UnknownNameError
        (a ValueError) An unknown name, naming the known ones.
    """
    return method if not isinstance(method, str) else INTERVAL_RULES.get(method)()
