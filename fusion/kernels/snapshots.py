"""Vehicle pose and persons at sensor frame times, interpolated between snapshots.

:func:`interpolate` is ``fusion.perception._SnapshotBatch.at`` in one compiled loop, with
the same arithmetic (bit for bit) and the same output order (person-major).
"""

from __future__ import annotations

import numba
import numpy as np

from fusion.kernels.common import JIT


@numba.njit(**JIT)
def interpolate(t, pose, xy, vxy, present, times):
    """See ``fusion.perception._SnapshotBatch.at``; ``xy``, ``vxy`` (n, s, 2), ``present``
    (n, s) over the snapshots ``t`` (s,), at the frame times ``times`` (f,)."""
    ns = len(t)
    nf = len(times)
    npers = present.shape[0]
    j = np.empty(nf, np.int64)
    w = np.empty(nf)
    out_pose = np.empty((nf, 3))
    for f in range(nf):
        # searchsorted(t, times[f], "left") - 1, clipped to a valid interval.
        lo, hi = 0, ns
        while lo < hi:
            mid = (lo + hi) // 2
            if t[mid] < times[f]:
                lo = mid + 1
            else:
                hi = mid
        jf = min(max(lo - 1, 0), ns - 2)
        j[f] = jf
        wf = (times[f] - t[jf]) / (t[jf + 1] - t[jf])
        w[f] = wf
        for c in range(3):
            out_pose[f, c] = pose[jf, c] * (1 - wf) + pose[jf + 1, c] * wf
    n = 0
    for p in range(npers):
        for f in range(nf):
            n += present[p, j[f]] or present[p, j[f] + 1]
    frame = np.empty(n, np.int64)
    person = np.empty(n, np.int64)
    pxy = np.empty((n, 2))
    pv = np.empty((n, 2))
    k = 0
    for p in range(npers):
        for f in range(nf):
            jf = j[f]
            a = present[p, jf]
            b = present[p, jf + 1]
            if not (a or b):
                continue
            frame[k] = f
            person[k] = p
            wf = w[f]
            for c in range(2):
                if a and b:
                    pxy[k, c] = xy[p, jf, c] * (1 - wf) + xy[p, jf + 1, c] * wf
                elif b:
                    pxy[k, c] = xy[p, jf + 1, c] - vxy[p, jf + 1, c] * (t[jf + 1] - times[f])
                else:
                    pxy[k, c] = xy[p, jf, c] + vxy[p, jf, c] * (times[f] - t[jf])
                pv[k, c] = vxy[p, jf + 1, c] if b else vxy[p, jf, c]
            k += 1
    return out_pose, frame, person, pxy, pv


@numba.njit(**JIT)
def unwrap(p):
    """``np.unwrap(p)`` (period 2 pi) of a 1-D array, in numpy's arithmetic."""
    n = len(p)
    up = p.copy()
    period = 2.0 * np.pi
    high = period / 2
    low = -high
    acc = 0.0
    for i in range(n - 1):
        dd = p[i + 1] - p[i]
        ddmod = (dd - low) % period + low
        if ddmod == low and dd > 0:
            ddmod = high
        ph = ddmod - dd
        if abs(dd) < high:
            ph = 0.0
        acc = ph if i == 0 else acc + ph
        up[i + 1] = p[i + 1] + acc
    return up


@numba.njit(**JIT)
def fill(n_persons, counts, inv, xy, vxy):
    """Per-person arrays over the snapshots from the snapshots' rows (``counts`` rows each,
    person ``inv`` of each row): xy, vxy (n, s, 2) and present (n, s)."""
    ns = len(counts)
    out_xy = np.zeros((n_persons, ns, 2))
    out_v = np.zeros((n_persons, ns, 2))
    present = np.zeros((n_persons, ns), np.bool_)
    k = 0
    for j in range(ns):
        for _ in range(counts[j]):
            p = inv[k]
            out_xy[p, j, 0] = xy[k, 0]
            out_xy[p, j, 1] = xy[k, 1]
            out_v[p, j, 0] = vxy[k, 0]
            out_v[p, j, 1] = vxy[k, 1]
            present[p, j] = True
            k += 1
    return out_xy, out_v, present
