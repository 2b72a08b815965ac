"""The hit tracker's per-batch bookkeeping in compiled loops (same values as
:meth:`fusion.tracker.HitTracker.update`)."""

from __future__ import annotations

import numba
import numpy as np

from fusion.kernels.common import JIT


@numba.njit(**JIT)
def last_per_step_and_id(step, cid, n_ids):
    """Indices of the last observation of each (step, id), sorted by (step, id)."""
    key = step * (n_ids + 1) + cid
    order = np.argsort(key, kind="mergesort")
    n = len(key)
    out = np.empty(n, np.int64)
    m = 0
    for i in range(n):
        if i == n - 1 or key[order[i + 1]] != key[order[i]]:
            out[m] = order[i]
            m += 1
    return out[:m]


@numba.njit(**JIT)
def _search(a, v, right):
    lo, hi = 0, len(a)
    while lo < hi:
        mid = (lo + hi) // 2
        if a[mid] < v or (right and a[mid] == v):
            lo = mid + 1
        else:
            hi = mid
    return lo


@numba.njit(**JIT)
def accumulate(hits, q_id, q_step, e_id, e_step, e_hits, n_out):
    """Cumulative hits of each query (id, step): the total before the batch plus the batch's
    hits of that id up to that step; then the batch's hits are added to ``hits`` in place."""
    nq = len(q_id)
    cum = np.empty(nq)
    for i in range(nq):
        cum[i] = hits[q_id[i]]
    ne = len(e_id)
    if ne:
        key_e = e_id * (n_out + 1) + e_step
        order = np.argsort(key_e, kind="mergesort")
        ke = key_e[order]
        cs = np.cumsum(e_hits[order])
        for i in range(nq):
            pos = _search(ke, q_id[i] * (n_out + 1) + q_step[i], True) - 1
            start = _search(ke, q_id[i] * (n_out + 1), False) - 1
            hi = cs[pos] if pos >= 0 else 0.0
            lo = cs[start] if start >= 0 else 0.0
            cum[i] = cum[i] + (hi - lo if pos > start else 0.0)
        for k in range(ne):
            hits[e_id[k]] += e_hits[k]
    return cum


@numba.njit(**JIT)
def accumulate_decayed(val, t_last, peak, q_id, q_step, e_id, e_step, e_hits, step_t_s,
                       decay_s):
    """Running peak of each query's (id, step) exponentially decayed hit sum.

    ``val`` (decayed sum at ``t_last``), ``t_last`` (s, ``-inf`` before any hit) and ``peak``
    (running peak) per cluster id are the state before the batch and are updated in place;
    the batch's events at output step ``e_step`` happen at ``step_t_s[e_step]``.
    """
    n_out = len(step_t_s)
    nq = len(q_id)
    cum = np.empty(nq)
    for i in range(nq):
        cum[i] = peak[q_id[i]]
    ne = len(e_id)
    if ne:
        key_e = e_id * (n_out + 1) + e_step
        order = np.argsort(key_e, kind="mergesort")
        ke = key_e[order]
        pk = np.empty(ne)
        for j in range(ne):
            k = order[j]
            c = e_id[k]
            t = step_t_s[e_step[k]]
            v = e_hits[k]
            if t_last[c] > -np.inf:
                v += val[c] * np.exp(-(t - t_last[c]) / decay_s)
            val[c] = v
            t_last[c] = t
            if v > peak[c]:
                peak[c] = v
            pk[j] = peak[c]
        for i in range(nq):
            pos = _search(ke, q_id[i] * (n_out + 1) + q_step[i], True) - 1
            start = _search(ke, q_id[i] * (n_out + 1), False) - 1
            if pos > start:
                cum[i] = pk[pos]
    return cum
