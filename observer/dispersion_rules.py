"""Dispersion scopes: whose walking units estimate a link's over-dispersion phi.

A rule turns the per-link sums of the units' hits into every link's phi
(:meth:`DispersionRule.link_phi`) and says which phi the time profile uses
(:meth:`DispersionRule.profile_phi`). The built-ins live in :mod:`observer.dispersion`
(where phi is derived) and are registered here by reference, so this module imports none
of them and :class:`observer.config.ObserverConfig` reads the names for its
``dispersion_scope`` choices. Adding a scope is one class and one line::

    from observer.dispersion_rules import DISPERSION_RULES

    @DISPERSION_RULES.register("capped")
    class Capped:
        \"\"\"Each link's own phi, at most 3.\"\"\"

        def link_phi(self, s1, s2, prior_hits):
            return np.minimum(np.where(s1 > 0, s2 / np.maximum(s1, 1), 1.0), 3.0)

        def profile_phi(self, log_phi, window_phi):
            return window_phi
"""

from __future__ import annotations

from typing import Protocol

import numpy as np

from campus_core.registry import Registry


class DispersionRule(Protocol):
    """A dispersion scope (:func:`observer.dispersion.dispersion` derives phi)."""

    def link_phi(self, s1: np.ndarray, s2: np.ndarray, prior_hits: float) -> np.ndarray:
        """phi of every link, shape (L,), from ``s1 = sum_c M_c`` and ``s2 = sum_c M_c^2``
        over each link's units (shape (L,); at least one hit in all); ``prior_hits`` is the
        config's ``dispersion_prior_hits``."""
        ...

    def profile_phi(self, log_phi: np.ndarray, window_phi: np.ndarray) -> np.ndarray:
        """phi of every time-profile row: its link's phi over the whole log (``log_phi``) or
        the units inside the row's sliding window alone (``window_phi``)."""
        ...


#: dispersion_scope name -> rule class (instantiated without arguments)
DISPERSION_RULES: Registry[type[DispersionRule]] = Registry("dispersion scope",
                                                           group="dispersion_rules")
DISPERSION_RULES.register("shrunk", "observer.dispersion:ShrunkScope",
                          summary="each link's own units with pseudo-hits at the network's "
                          "phi (default)")
DISPERSION_RULES.register("network", "observer.dispersion:NetworkScope",
                          summary="one phi from every link's units")
DISPERSION_RULES.register("link", "observer.dispersion:LinkScope",
                          summary="each link's own units alone")

#: Config fields that the dispersion rules read (they act only after the candidate windows).
DISPERSION_FIELDS = ("ci_overdispersion", "dispersion_scope", "dispersion_prior_hits")


def dispersion_rule(scope: str | DispersionRule) -> DispersionRule:
    """The rule registered as ``scope`` (a rule object is returned as it is).

    Raises
    ------
    campus_core.UnknownNameError
        (a ValueError) An unknown name, naming the known ones.
    """
    return scope if not isinstance(scope, str) else DISPERSION_RULES.get(scope)()
