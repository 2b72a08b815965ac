"""How sure an estimate is, as the figures and the view show it: one rule for both.

- **Reliable** estimates are those with at least :data:`observer.rows.RELIABLE_EXPOSURE_S`
  of exposure (the headline's rule, estimates.csv's ``reliable`` column). Others are drawn
  faded, apart from the reliable ones, and never set the colour scale.
- **Colour scale**: viridis from 0 to the :data:`COLOUR_QUANTILE` quantile of the finite
  rates of the reliable rows of every method (:func:`colour_top`). A link seen for a few
  seconds can read 50 times the truth; leaving such rows out of the scale keeps every
  well-observed link readable, and the quantile keeps a rare high reliable rate from
  flattening the rest. ``map.png`` and ``view.html`` of one run compute it from the same
  rows, so a link has one colour in both.
"""

from __future__ import annotations

import numpy as np

from observer.rows import RELIABLE_EXPOSURE_S, reliable

__all__ = ["COLOUR_QUANTILE", "RELIABLE_EXPOSURE_S", "colour_top", "low_exposure_text",
           "reliable", "scale_text"]

#: Quantile of the reliable rows' rates where the colour scale ends (numpy's linear rule).
COLOUR_QUANTILE = 0.95


def colour_top(rate_per_min: np.ndarray, exposure_s: np.ndarray,
               quantile: float = COLOUR_QUANTILE) -> float:
    """Upper end (ped/min) of the colour scale.

    Parameters
    ----------
    rate_per_min : array_like, shape (n,)
        Rates of every row shown (all methods); NaN ignored.
    exposure_s : array_like, shape (n,)
        Their exposure (s).
    quantile : float
        In (0, 1].

    Returns
    -------
    float
        The ``quantile`` of the finite rates of the reliable rows; when there is none (or it
        is 0), the largest finite rate of any row; 1 when that is not positive either.

    Examples
    --------
    >>> colour_top([1.0, 2.0, 80.0], [600.0, 600.0, 2.0], quantile=1.0)
    2.0
    """
    r = np.asarray(rate_per_min, dtype=float)
    ok = np.isfinite(r)
    sure = ok & reliable(exposure_s)
    top = float(np.quantile(r[sure], quantile)) if sure.any() else 0.0
    if not top > 0:
        top = float(r[ok].max()) if ok.any() else 0.0
    return top if top > 0 else 1.0


def low_exposure_text() -> str:
    """The legend's words for a faded link."""
    return f"faded: < {RELIABLE_EXPOSURE_S:g} s of exposure (not reliable)"


def scale_text(top: float, quantile: float = COLOUR_QUANTILE) -> str:
    """The legend's words for the colour scale ending at ``top`` (ped/min)."""
    return (f"colour 0 to {top:.3g} ped/min: the {quantile:.0%} quantile of the reliable "
            "rates of all methods; higher in the top colour")
