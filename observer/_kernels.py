"""The estimator's one sequential loop (the greedy independence rule), in two forms.

The rule has no numpy form: whether a window is accepted depends on the windows accepted
before it. :func:`accept_greedy` runs it as a plain Python loop over sorted lists (about
1 us per window) or, for many windows, compiled with numba (about 20 ns per window). The
compiled form is used only from :data:`COMPILED_MIN_WINDOWS` windows on: loading it starts
numba's LLVM (~0.5 s, ~190 MB of memory), which one estimate of a short log does not repay
(an online observer, which re-runs the rule at every update, compiles it sooner). Both forms make
the same float comparisons in the same order, so they accept the same windows.
"""

from __future__ import annotations

import bisect

import numpy as np

#: From this many candidate windows on, the compiled loop is used (if numba is installed).
COMPILED_MIN_WINDOWS = 20000

_compiled = None


def accept_greedy(link: np.ndarray, t1: np.ndarray, t2: np.ndarray, order: np.ndarray,
                  n_links: int, eps: float, compiled_min: int = COMPILED_MIN_WINDOWS
                  ) -> np.ndarray:
    """Keep a window unless its [t1, t2] overlaps (by more than eps) an accepted one of its
    link; windows taken in ``order``. Accepted intervals of a link are kept sorted and
    disjoint, so only the two neighbours of the insertion point are compared. The compiled
    loop runs from ``compiled_min`` windows on."""
    if len(order) >= compiled_min:
        fn = _compiled_loop()
        if fn is not None:
            return fn(link, t1, t2, order, n_links, eps)
    return _python_loop(link, t1, t2, order, eps)


def _python_loop(link, t1, t2, order, eps) -> np.ndarray:
    keep = np.zeros(len(link), dtype=bool)
    starts: dict[int, list[float]] = {}
    ends: dict[int, list[float]] = {}
    lk, a_all, b_all = link.tolist(), t1.tolist(), t2.tolist()
    for i in order.tolist():
        li = lk[i]
        a, b = a_all[i], b_all[i]
        st = starts.setdefault(li, [])
        en = ends.setdefault(li, [])
        pos = bisect.bisect_right(st, a)
        if pos > 0 and en[pos - 1] > a + eps:
            continue
        if pos < len(st) and st[pos] < b - eps:
            continue
        st.insert(pos, a)
        en.insert(pos, b)
        keep[i] = True
    return keep


def _compiled_loop():
    global _compiled
    if _compiled is None:
        try:
            import numba
        except ImportError:  # pragma: no cover - numba is a dependency
            _compiled = False
            return None
        _compiled = numba.njit(cache=True)(_loop_body)
    return _compiled or None


def _loop_body(link, t1, t2, order, n_links, eps):  # compiled by numba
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
        lo_ = 0
        hi_ = m
        while lo_ < hi_:  # bisect_right of a among the link's accepted starts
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


def merge_runs(group: np.ndarray, lo: np.ndarray, hi: np.ndarray, tol: float
               ) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Union of intervals per group; rows sorted by (group, lo).

    Returns the first row of every merged run, its lower and its upper bound. A run ends
    where the next interval of the group starts more than ``tol`` above the running maximum
    of the group's upper bounds. Exact: the running maximum is taken over integer ranks
    (offset by group), so no bound is ever shifted and rounded.
    """
    n = len(lo)
    if n == 0:
        e = np.zeros(0, np.int64)
        return e, np.zeros(0), np.zeros(0)
    by_hi = np.argsort(hi, kind="stable")
    rank = np.empty(n, np.int64)
    rank[by_hi] = np.arange(n)
    key = group.astype(np.int64) * n + rank
    run = np.maximum.accumulate(key) - group.astype(np.int64) * n
    run_max = hi[by_hi][run]
    change = np.concatenate([[True], group[1:] != group[:-1]])
    new = change.copy()
    new[1:] |= lo[1:] > run_max[:-1] + tol
    starts = np.flatnonzero(new)
    return starts, lo[starts], np.maximum.reduceat(hi, starts)
