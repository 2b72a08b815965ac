"""Compiled loops of the estimator (numba): each is a sequential rule with no numpy form."""

from __future__ import annotations

import numba
import numpy as np


@numba.njit(cache=True)
def merge_runs(group: np.ndarray, lo: np.ndarray, hi: np.ndarray, tol: float
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Union of intervals per group; rows sorted by (group, lo).

    Returns the first row of every merged run, its lower and its upper bound. A run ends
    where the next interval of the group starts more than ``tol`` above its running
    maximum. Exact: bounds are copied, never offset.
    """
    n = len(lo)
    first = np.empty(n, np.int64)
    x2 = np.empty(n)
    x1 = np.empty(n)
    m = 0
    for r in range(n):
        if m > 0 and group[r] == group[first[m - 1]] and lo[r] <= x1[m - 1] + tol:
            if hi[r] > x1[m - 1]:
                x1[m - 1] = hi[r]
            continue
        first[m] = r
        x2[m] = lo[r]
        x1[m] = hi[r]
        m += 1
    return first[:m], x2[:m], x1[:m]


@numba.njit(cache=True)
def accept_greedy(link: np.ndarray, t1: np.ndarray, t2: np.ndarray, order: np.ndarray,
                  n_links: int, eps: float) -> np.ndarray:
    """Keep a window unless its [t1, t2] overlaps (by more than eps) an accepted one of its
    link; windows taken in ``order``. Accepted intervals of a link are kept sorted and
    disjoint, so only the two neighbours of the insertion point are compared."""
    n = len(order)
    keep = np.zeros(len(link), np.bool_)
    count = np.zeros(n_links, np.int64)
    for i in range(n):
        count[link[order[i]]] += 1
    offs = np.zeros(n_links + 1, np.int64)
    for li in range(n_links):
        offs[li + 1] = offs[li] + count[li]
    starts = np.empty(max(n, 1))
    ends = np.empty(max(n, 1))
    used = np.zeros(n_links, np.int64)
    for ii in range(n):
        i = order[ii]
        li = link[i]
        a = t1[i]
        b = t2[i]
        base = offs[li]
        m = used[li]
        # bisect_right of a among the link's accepted starts
        lo_ = 0
        hi_ = m
        while lo_ < hi_:
            mid = (lo_ + hi_) // 2
            if a < starts[base + mid]:
                hi_ = mid
            else:
                lo_ = mid + 1
        pos = lo_
        if pos > 0 and ends[base + pos - 1] > a + eps:
            continue
        if pos < m and starts[base + pos] < b - eps:
            continue
        for q in range(m, pos, -1):
            starts[base + q] = starts[base + q - 1]
            ends[base + q] = ends[base + q - 1]
        starts[base + pos] = a
        ends[base + pos] = b
        used[li] = m + 1
        keep[i] = True
    return keep
