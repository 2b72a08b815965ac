r"""Moving-observer windows and the independence rule (paper IV-B).

Counting
--------
At an observation instant t a vehicle sees the stretch [x2, x1] (d = x1 - x2) of a link;
the n matched (moving) walkers whose arclength lies in it are the window's count. Which
speed turns d into an exposure tau is derived in :mod:`observer.exposure`.

Independence
------------
A window's projected observation times are [t1, t2] = [t - x1/v, t - x2/v] with v the
window's exposure speed (so t2 - t1 = tau). Candidate windows of a link, from all vehicles,
are taken in order of (t, vehicle, x2); one that overlaps an earlier *accepted* window of
that link is discarded (paper IV-B3). With the ``"link"`` and ``"pooled"`` rules the
acceptance depends only on geometry and the log's speeds, not on the window's own count,
so discarding adds no bias. The same rule across the fleet means an overlapping window is
never counted twice. Walkers slower than v can still be counted in two accepted windows;
:mod:`observer.dispersion` accounts for that in the interval.
"""

from __future__ import annotations

from dataclasses import dataclass, fields

import numpy as np

from observer._kernels import COMPILED_MIN_WINDOWS, accept_greedy


@dataclass(frozen=True)
class Windows:
    """Candidate (or accepted) windows, one row per (instant, vehicle, link, piece).

    Attributes
    ----------
    t_s : ndarray, shape (W,)
        Observation time (s).
    vehicle : ndarray of int, shape (W,)
        Vehicle index (rank of its id among the log's sorted vehicle ids).
    link : ndarray of int, shape (W,)
    x2_m, x1_m : ndarray, shape (W,)
        Observed stretch (m).
    n : ndarray of int, shape (W,)
        Matched walkers inside the stretch.
    sum_speed : ndarray, shape (W,)
        Sum of their along-link speeds (m/s).
    sum_inv_speed : ndarray, shape (W,)
        Sum of their inverse speeds (s/m).
    """

    t_s: np.ndarray
    vehicle: np.ndarray
    link: np.ndarray
    x2_m: np.ndarray
    x1_m: np.ndarray
    n: np.ndarray
    sum_speed: np.ndarray
    sum_inv_speed: np.ndarray

    def __len__(self) -> int:
        return len(self.t_s)

    def take(self, idx: np.ndarray) -> Windows:
        """Rows ``idx``."""
        return Windows(*(getattr(self, f.name)[idx] for f in fields(self)))


def count_in_pieces(
    piece_key: np.ndarray, x2: np.ndarray, x1: np.ndarray,
    point_key: np.ndarray, s: np.ndarray, speed: np.ndarray,
) -> tuple[np.ndarray, np.ndarray, np.ndarray, np.ndarray, np.ndarray]:
    """Count points inside pieces with the same key, and sum their speeds.

    Parameters
    ----------
    piece_key : ndarray of int, shape (Q,)
        Sorted key of each piece (e.g. instant * L + link).
    x2, x1 : ndarray, shape (Q,)
        Piece bounds (m).
    point_key : ndarray of int, shape (P,)
    s, speed : ndarray, shape (P,)
        Point arclength (m) and along-link speed (m/s, > 0).

    Returns
    -------
    n, sum_speed, sum_inv_speed : ndarray, shape (Q,)
        The sums run over a piece's points in their array order.
    hit_piece, hit_point : ndarray of int, shape (H,)
        Every (piece, point) pair counted, sorted by (piece, point).
    """
    q = len(piece_key)
    n = np.zeros(q, dtype=np.int64)
    sv = np.zeros(q)
    siv = np.zeros(q)
    hp: list[np.ndarray] = [np.zeros(0, np.int64)]
    hq: list[np.ndarray] = [np.zeros(0, np.int64)]
    if q == 0 or len(point_key) == 0:
        return n, sv, siv, hp[0], hq[0]
    pidx = np.arange(len(point_key))
    lo = np.searchsorted(piece_key, point_key, side="left")
    hi = np.searchsorted(piece_key, point_key, side="right")
    width = hi - lo
    for j in range(int(width.max(initial=0))):
        idx = lo + j
        valid = j < width
        idx_v = idx[valid]
        inside = (s[valid] >= x2[idx_v]) & (s[valid] <= x1[idx_v])
        hit = idx_v[inside]
        sp = speed[valid][inside]
        # all points of one piece share its key, hence one j: added in array order
        np.add.at(n, hit, 1)
        np.add.at(sv, hit, sp)
        np.add.at(siv, hit, 1.0 / sp)
        hp.append(hit)
        hq.append(pidx[valid][inside])
    hit_piece, hit_point = np.concatenate(hp), np.concatenate(hq)
    order = np.lexsort((hit_point, hit_piece))
    return n, sv, siv, hit_piece[order], hit_point[order]


def accept_independent(
    link: np.ndarray, t1: np.ndarray, t2: np.ndarray, order: np.ndarray, eps: float = 1e-9,
    n_links: int | None = None, compiled_min: int = COMPILED_MIN_WINDOWS,
) -> np.ndarray:
    """Greedy independence rule: keep a window unless it overlaps an accepted one.

    Parameters
    ----------
    link : ndarray of int, shape (W,)
    t1, t2 : ndarray, shape (W,)
        Projected windows (s), t1 <= t2.
    order : ndarray of int, shape (W,)
        Processing order (earlier first).
    eps : float
        Windows that only touch (within eps s) do not overlap.
    n_links : int, optional
        Number of links (default: ``link.max() + 1``).
    compiled_min : int
        From this many windows on, run the compiled loop (:mod:`observer._kernels`).

    Returns
    -------
    ndarray of bool, shape (W,)
        Accepted.
    """
    link = np.asarray(link, np.int64)
    if len(link) == 0:
        return np.zeros(0, bool)
    nl = int(link.max()) + 1 if n_links is None else int(n_links)
    return accept_greedy(link, np.asarray(t1, float), np.asarray(t2, float),
                         np.asarray(order, np.int64), nl, float(eps), compiled_min)
