"""Exposure speed rules: which speed turns an observed stretch into a window's exposure.

A rule is a small object with one method, :meth:`SpeedRule.speeds`; the built-ins live in
:mod:`observer.exposure` (where their derivation is) and are registered here by reference,
so this module imports none of them and :class:`observer.config.ObserverConfig` can read
the names for its ``speed_average`` choices. Adding a rule is one class and one line::

    from observer.speed_rules import SPEED_RULES, ExposureSpeeds

    @SPEED_RULES.register("median")
    class MedianSpeed:
        \"\"\"Every window at the median of the windows' mean speeds.\"\"\"

        def speeds(self, windows, units, n_links, cfg):
            ...
            return ExposureSpeeds(window_mps, link_mps, np.zeros(n_links))

and ``speed_average = "median"`` (or ``campus-mod estimate --speed-average median``).
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import TYPE_CHECKING, Protocol

import numpy as np

from campus_core.registry import Registry

if TYPE_CHECKING:
    from observer.config import ObserverConfig
    from observer.exposure import SpeedUnits
    from observer.windows import Windows


@dataclass(frozen=True)
class ExposureSpeeds:
    """What a speed rule gives the estimator.

    Attributes
    ----------
    window_mps : ndarray, shape (W,)
        Exposure speed of every candidate window (m/s): its exposure is ``(x1 - x2) / v``
        and its projected window ``[t - x1 / v, t - x2 / v]``.
    link_mps : ndarray, shape (L,)
        The link's exposure speed, reported per link (m/s; NaN when the rule has none per
        link, e.g. a speed per window).
    log_var : ndarray, shape (L,)
        Variance of the log of each link's speed that the interval includes (0: none).
    """

    window_mps: np.ndarray
    link_mps: np.ndarray
    log_var: np.ndarray


class SpeedRule(Protocol):
    """An exposure rule (:mod:`observer.exposure` derives the built-in ones)."""

    def speeds(self, windows: Windows, units: SpeedUnits, n_links: int,
               cfg: ObserverConfig) -> ExposureSpeeds:
        """Exposure speeds of the candidate ``windows`` (every window of the log so far).

        Parameters
        ----------
        windows : observer.windows.Windows
            Candidate windows with their snapshot speed sums.
        units : observer.exposure.SpeedUnits
            Snapshot speeds summed per walking unit.
        n_links : int
        cfg : ObserverConfig
            The estimator's config (``prior_speed_mps``, ``speed_credibility_k``,
            ``ci_speed`` are the built-ins' parameters).
        """
        ...


#: speed_average name -> rule class (instantiated without arguments)
SPEED_RULES: Registry[type[SpeedRule]] = Registry("exposure speed rule", group="speed_rules")
SPEED_RULES.register("link", "observer.exposure:LinkSpeed",
                     summary="each link's own snapshot mean speed over the whole log (with "
                     "speed_credibility_k > 0 or none, shrunk toward the pooled one; by "
                     "default 0, not shrunk) (default)")
SPEED_RULES.register("pooled", "observer.exposure:PooledSpeed",
                     summary="one arithmetic mean of every snapshot speed")
SPEED_RULES.register("paper", "observer.exposure:PaperSpeed",
                     summary="harmonic mean of the window's own speeds (the paper's)")

#: Config fields that the speed rules read, besides ``speed_average`` (they act only after
#: the candidate windows, like the rule itself).
SPEED_FIELDS = ("speed_average", "speed_credibility_k", "prior_speed_mps", "ci_speed")


def speed_rule(name: str | SpeedRule) -> SpeedRule:
    """The rule registered as ``name`` (a rule object is returned as it is).

    Raises
    ------
    campus_core.UnknownNameError
        (a ValueError) An unknown name, naming the known ones.
    """
    return name if not isinstance(name, str) else SPEED_RULES.get(name)()
