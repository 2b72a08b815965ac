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

Detection that depends on the window
    A walker seen only briefly is tracked less often: a window whose stretch is cut short by
    the sector's edge or by an occluder holds walkers the perception has seen for a fraction
    of a second, and a track needs hits before it is confirmed. (On four 1 h fusion runs of
    the realistic world 12 of 31 walkers were tracked in stretches shorter than 2.5 m, 1512
    of 1565 in stretches of 10 m or more.) A calibration can therefore be *binned by stretch
    length*: ``p_b`` for windows whose stretch ``d = x1 - x2`` is in ``[e_b, e_{b+1})``,
    each with its own ``h_b`` of ``n_b`` and Jeffreys posterior. A link's count is then
    Poisson with mean
    ``lambda sum_i p_{b(i)} tau_i`` over its windows, so with ``T_b`` the link's exposure in
    bin ``b`` and ``w_b = T_b / T`` its share,

    .. math:: \bar p = \sum_b w_b\, p_b, \qquad \hat\lambda = N / (T \hat{\bar p}),

    ``hat p_b = h_b / n_b`` (the MLE again). The bins' posteriors are independent, so
    ``E[bar p] = sum w_b E[p_b]`` and ``Var[bar p] = sum w_b^2 Var[p_b]``; the interval uses the
    Beta with these two moments in place of the single posterior (moment matching: exact for
    one bin, and ``Var < E (1 - E)`` always holds for such a mixture, so the Beta exists).
    Assumption: ``p`` depends on the window through its stretch length alone (not the walker's
    pace or the link); a calibration of one bin is the pooled model above.

The interval of a corrected rate is :mod:`observer.detected_interval`'s, and a calibration
against the truth is measured by :mod:`observer.detection_calibration`.
"""

from __future__ import annotations

import itertools
import math
import re
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np

from observer.errors import ObserverInputError

#: Lower edges (m) of the stretch-length bins a calibration counts in: a window's stretch
#: is in bin b when ``LENGTH_EDGES_M[b] <= x1 - x2 < LENGTH_EDGES_M[b + 1]``. Assumption:
#: quarter-steps of the observer's 20 m range up to half of it resolve where detection
#: changes (a stretch cut short by the sector's edge or an occluder); longer stretches are
#: one bin. Bins a calibration leaves without a hit are merged into their neighbour.
LENGTH_EDGES_M = (0.0, 2.5, 5.0, 7.5, 10.0)
#: Columns of a binned calibration's CSV (``detection.csv`` of a fusion run).
TABLE_COLUMNS = ("min_length_m", "hits", "total")

_FORM = re.compile(r"^\s*(-?\d+)\s*/\s*(-?\d+)\s*$")


def _check_edges(edges_m: Sequence[Any]) -> None:
    """Stretch-length bin edges: numbers from 0 m, increasing (error otherwise)."""
    if any(not isinstance(v, int | float | np.integer | np.floating) or isinstance(v, bool)
           for v in edges_m) or float(edges_m[0]) != 0.0 or any(
            not float(b) > float(a) for a, b in itertools.pairwise(edges_m)):
        raise ObserverInputError("detection: expected min_length_m from 0 m, increasing, "
                                 f"got {list(edges_m)}")


def length_bins(edges_m: Sequence[float], length_m: np.ndarray) -> np.ndarray:
    """Bin index of each stretch length (m) among bins with lower edges ``edges_m``."""
    return np.maximum(np.searchsorted(np.asarray(edges_m, float), np.asarray(length_m, float),
                                      side="right") - 1, 0)


def beta_var(a: np.ndarray | float, b: np.ndarray | float) -> np.ndarray | float:
    """Variance of Beta(a, b)."""
    return a * b / ((a + b) ** 2 * (a + b + 1.0))


def table_csv(edges_m: Sequence[float], hits: Sequence[int], total: Sequence[int]) -> str:
    """Bins as CSV of :data:`TABLE_COLUMNS`."""
    rows = [",".join(TABLE_COLUMNS)]
    rows += [f"{e:g},{h},{n}" for e, h, n in zip(edges_m, hits, total, strict=True)]
    return "\n".join(rows) + "\n"


def bins_list(edges_m: Sequence[float], hits: Sequence[int], total: Sequence[int]
               ) -> list[dict[str, Any]]:
    """Bins as plain data (summary.json): min_length_m, hits, total, p (NaN without walkers)."""
    return [{"min_length_m": e, "hits": h, "total": n, "p": h / n if n else float("nan")}
            for e, h, n in zip(edges_m, hits, total, strict=True)]


@dataclass(frozen=True)
class Detection:
    """A detection calibration: the perception tracked ``hits`` of ``total`` true walkers.

    Optionally binned by the window's stretch length (module docstring, "Detection that
    depends on the window"): :meth:`by_length`.

    Attributes
    ----------
    hits : int
        True walkers the perception tracked (HITS, ``1 <= hits <= total``; the sum over the
        bins when binned).
    total : int
        True walkers the calibration saw (TOTAL, >= 1).
    edges_m : tuple of float
        Lower edges of the stretch-length bins (m), from 0, increasing; empty: not binned.
    bin_hits, bin_total : tuple of int
        HITS and TOTAL of each bin (``1 <= hit <= total`` in every bin).
    """

    hits: int
    total: int
    edges_m: tuple[float, ...] = ()
    bin_hits: tuple[int, ...] = ()
    bin_total: tuple[int, ...] = ()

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
        if not (self.edges_m or self.bin_hits or self.bin_total):
            return
        e, h, n = self.edges_m, self.bin_hits, self.bin_total
        if not (len(e) == len(h) == len(n) >= 1):
            raise ObserverInputError("detection: expected one min_length_m, hits and total per "
                                     f"bin, got {len(e)}, {len(h)} and {len(n)}")
        _check_edges(e)
        for hb, nb in zip(h, n, strict=True):
            if any(isinstance(v, bool) or not isinstance(v, int | np.integer) for v in (hb, nb)
                   ) or not 1 <= hb <= nb:
                raise ObserverInputError("detection: expected 1 <= hits <= total in every "
                                         f"stretch-length bin, got {hb!r}/{nb!r}")
        if sum(h) != self.hits or sum(n) != self.total:
            raise ObserverInputError(f"detection: the bins sum to {sum(h)}/{sum(n)}, not "
                                     f"{self.hits}/{self.total}")
        object.__setattr__(self, "edges_m", tuple(float(v) for v in e))
        object.__setattr__(self, "bin_hits", tuple(int(v) for v in h))
        object.__setattr__(self, "bin_total", tuple(int(v) for v in n))

    @classmethod
    def by_length(cls, edges_m: Sequence[float], hits: Sequence[int], total: Sequence[int]
                  ) -> Detection:
        """A calibration binned by stretch length: bin b holds stretches from ``edges_m[b]``
        (m) to the next edge; ``hits[b]`` of ``total[b]`` walkers tracked there. Bins without
        a hit are merged into their neighbour (:func:`merge_bins`), so tables of several
        calibration runs with the same edges can be summed bin by bin."""
        if not (len(edges_m) == len(hits) == len(total) >= 1):
            raise ObserverInputError("detection: expected one min_length_m, hits and total per "
                                     f"bin, got {len(edges_m)}, {len(hits)} and {len(total)}")
        vals = list(hits) + list(total)
        if any(isinstance(v, bool) or not isinstance(v, int | np.integer) or v < 0
               for v in vals):
            raise ObserverInputError(f"detection: expected integer hits and totals >= 0, got "
                                     f"{list(hits)} and {list(total)}")
        _check_edges(edges_m)
        if any(h > n for h, n in zip(hits, total, strict=True)):
            raise ObserverInputError("detection: expected hits <= total in every "
                                     f"stretch-length bin, got {list(hits)} of {list(total)}")
        e, h, n = merge_bins([float(v) for v in edges_m], [int(v) for v in hits],
                             [int(v) for v in total])
        return cls(sum(h), sum(n), tuple(e), tuple(h), tuple(n))

    @property
    def binned(self) -> bool:
        """True when p depends on the stretch length (more than one bin)."""
        return len(self.edges_m) > 1

    def bin_of(self, length_m: np.ndarray) -> np.ndarray:
        """Bin index of each stretch length (m); 0 for every length when not binned."""
        if not self.binned:
            return np.zeros(np.shape(length_m), np.int64)
        return length_bins(self.edges_m, length_m)

    def link_posterior(self, exposure_by_bin: np.ndarray) -> RowDetection:
        """Each row's detection: ``bar p`` and its moment-matched Beta (module docstring).

        Parameters
        ----------
        exposure_by_bin : ndarray, shape (R, B)
            A row's (link's) exposure in each bin (s); rows without exposure get the pooled
            calibration (their rate is undefined anyway).

        Returns
        -------
        RowDetection
        """
        eb = np.asarray(exposure_by_bin, float)
        r = eb.shape[0]
        a0, b0 = self.posterior
        if not self.binned:
            return RowDetection(np.full(r, self.p), np.full(r, a0), np.full(r, b0))
        h = np.asarray(self.bin_hits, float)
        n = np.asarray(self.bin_total, float)
        a, b = h + 0.5, n - h + 0.5
        mean_b = a / (a + b)
        var_b = beta_var(a, b)
        tot = eb.sum(axis=1)
        seen = tot > 0
        w = eb[seen] / tot[seen, None]
        p_hat = np.full(r, self.p)
        ra, rb = np.full(r, a0), np.full(r, b0)
        p_hat[seen] = w @ (h / n)
        m = w @ mean_b
        v = (w ** 2) @ var_b
        k = m * (1.0 - m) / v - 1.0
        ra[seen], rb[seen] = m * k, (1.0 - m) * k
        return RowDetection(p_hat, ra, rb)

    def table_text(self) -> str:
        """The bins as CSV (:data:`TABLE_COLUMNS`; one bin from 0 m when not binned)."""
        return table_csv(self.edges_m or (0.0,), self.bin_hits or (self.hits,),
                          self.bin_total or (self.total,))

    def as_dict(self) -> dict[str, Any]:
        """Plain data (summary.json): hits, total, p, text and the bins (if binned)."""
        out: dict[str, Any] = {"hits": self.hits, "total": self.total, "p": self.p,
                               "text": self.text}
        if self.binned:
            out["bins"] = bins_list(self.edges_m, self.bin_hits, self.bin_total)
        return out

    @classmethod
    def parse(cls, value: Any, where: str = "detection", files: bool = True) -> Detection:
        """A calibration from ``"HITS/TOTAL"``, ``[HITS, TOTAL]``, ``{hits, total}``, a binned
        table ``{min_length_m: [...], hits: [...], total: [...]}``, the path of a CSV with
        those columns (:data:`TABLE_COLUMNS`, a fusion run's ``detection.csv``; only with
        ``files``) or itself.

        Raises
        ------
        observer.errors.ObserverInputError
            One line naming ``where`` and what was expected.
        """
        if isinstance(value, Detection):
            return value
        expected = ("expected HITS/TOTAL, two integers with 1 <= HITS <= TOTAL "
                    "(e.g. 214/237), or a detection.csv table")
        if isinstance(value, dict) and set(value) == set(TABLE_COLUMNS):
            cols = [value[c] for c in TABLE_COLUMNS]
            if not all(isinstance(c, list | tuple) for c in cols):
                raise ObserverInputError(f"{where}: expected lists {', '.join(TABLE_COLUMNS)}, "
                                         f"got {value!r}")
            try:
                return cls.by_length(*cols)
            except ObserverInputError as exc:
                raise ObserverInputError(f"{where}: {exc}") from None
        pair: tuple[Any, Any] | None = None
        if files and isinstance(value, str | Path) and not _FORM.match(str(value)) and (
                Path(value).suffix.lower() == ".csv" or Path(value).is_file()):
            return cls.read_table(Path(value))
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

    @classmethod
    def read_table(cls, path: Path) -> Detection:
        """A binned calibration from a CSV of :data:`TABLE_COLUMNS` (``detection.csv``).

        Raises
        ------
        observer.errors.ObserverInputError
            One line naming the file and what was expected.
        """
        if not path.is_file():
            raise ObserverInputError(f"{path}: no such file (expected a detection.csv with "
                                     f"columns {', '.join(TABLE_COLUMNS)}, or HITS/TOTAL)")
        lines = [ln.strip() for ln in path.read_text(errors="replace").splitlines()
                 if ln.strip()]
        if not lines or tuple(c.strip() for c in lines[0].split(",")) != TABLE_COLUMNS:
            raise ObserverInputError(f"{path}: expected the header "
                                     f"{','.join(TABLE_COLUMNS)}")
        cols: list[list[Any]] = [[], [], []]
        for k, ln in enumerate(lines[1:], start=2):
            parts = [c.strip() for c in ln.split(",")]
            try:
                if len(parts) != 3:
                    raise ValueError
                cols[0].append(float(parts[0]))
                cols[1].append(int(parts[1]))
                cols[2].append(int(parts[2]))
            except ValueError:
                raise ObserverInputError(f"{path}: line {k}: expected min_length_m (m), hits "
                                         f"and total (integers), got {ln!r}") from None
        if not cols[0]:
            raise ObserverInputError(f"{path}: expected at least one bin below the header")
        try:
            return cls.by_length(*cols)
        except ObserverInputError as exc:
            raise ObserverInputError(f"{path}: {exc}") from None

    @property
    def p(self) -> float:
        """Point estimate of the detection probability, ``hits / total``."""
        return self.hits / self.total

    @property
    def text(self) -> str:
        """``"HITS/TOTAL"``."""
        return f"{self.hits}/{self.total}"

    def describe(self) -> str:
        """One line: ``HITS/TOTAL (p = ..)``, and the bins' p when binned."""
        out = f"{self.text} (p = {self.p:.3f})"
        if self.binned:
            bins = ", ".join(f">= {e:g} m {h}/{n}" for e, h, n in
                             zip(self.edges_m, self.bin_hits, self.bin_total, strict=True))
            out += f" by stretch length: {bins}"
        return out

    @property
    def posterior(self) -> tuple[float, float]:
        """Jeffreys posterior Beta(a, b) of p: ``(hits + 1/2, total - hits + 1/2)``."""
        return self.hits + 0.5, self.total - self.hits + 0.5

    def posterior_sd(self) -> float:
        """Posterior standard deviation of p."""
        return math.sqrt(beta_var(*self.posterior))


@dataclass(frozen=True)
class RowDetection:
    """Detection of each output row (link, or profile point): point estimate and posterior.

    Attributes
    ----------
    p : ndarray, shape (R,)
        ``hat bar p``, the rate's divisor.
    a, b : ndarray, shape (R,)
        Beta posterior (or its moment match) of the row's detection probability.
    """

    p: np.ndarray
    a: np.ndarray
    b: np.ndarray

    def take(self, idx: np.ndarray) -> RowDetection:
        """Rows ``idx``."""
        return RowDetection(self.p[idx], self.a[idx], self.b[idx])


def exposure_by_bin(link: np.ndarray, length_m: np.ndarray, tau_s: np.ndarray, n_links: int,
                    detection: Detection) -> np.ndarray:
    """Exposure (s) of each link in each of ``detection``'s stretch-length bins, shape (L, B),
    from windows ``link``, ``length_m`` (x1 - x2) and ``tau_s``."""
    nb = max(len(detection.edges_m), 1)
    b = detection.bin_of(length_m)
    flat = np.bincount(np.asarray(link, np.int64) * nb + b, weights=tau_s,
                       minlength=n_links * nb)
    return flat.reshape(n_links, nb)

def merge_bins(edges_m: Sequence[float], hits: Sequence[int], total: Sequence[int]
               ) -> tuple[list[float], list[int], list[int]]:
    """Stretch-length bins with at least one hit each: a bin without one is merged into the
    next longer bin (the longest into the one below it). Without a hit a bin's Beta posterior
    would put its p near 0 and a link seen only there would get an unbounded rate.

    Returns the merged ``(edges_m, hits, total)``; one bin from 0 m when only one is left.
    """
    e, h, n = list(edges_m), list(hits), list(total)
    k = 0
    while k < len(e) and len(e) > 1:
        if h[k] >= 1:
            k += 1
            continue
        j = k + 1 if k + 1 < len(e) else k - 1
        h[j] += h[k]
        n[j] += n[k]
        lo = min(e[j], e[k])
        del e[k], h[k], n[k]
        j = j - 1 if j > k else j
        e[j] = lo
        k = 0
    return e, h, n
