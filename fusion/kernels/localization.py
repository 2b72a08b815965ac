"""The localization error's AR(1) recursion and its interpolation in a compiled loop (same
values as :meth:`fusion.localization.LocalizationError.sample`, which uses
``scipy.signal.lfilter`` and ``np.interp``)."""

from __future__ import annotations

import numba
import numpy as np

from fusion.kernels.common import JIT


@numba.njit(**JIT)
def ar1(x, z0, a1):
    """``lfilter([1.0], [1.0, a1], x, axis=0, zi=z0[None])[0]`` for (n, 3) ``x``, in scipy's
    order: ``y = z + 1.0 x``, then ``z = 0.0 x - a1 y``."""
    n, m = x.shape
    y = np.empty((n, m))
    for k in range(m):
        z = z0[k]
        for i in range(n):
            yi = z + 1.0 * x[i, k]
            z = x[i, k] * 0.0 - yi * a1
            y[i, k] = yi
    return y


@numba.njit(**JIT)
def interp_columns(q, xp, fp):
    """``np.interp(q, xp, fp[:, k])`` for every column ``k`` of ``fp``, in numpy's
    arithmetic (``slope * (x - xp[j]) + fp[j]``, exact at the grid points)."""
    nq, n = len(q), len(xp)
    m = fp.shape[1]
    out = np.empty((nq, m))
    for i in range(nq):
        x = q[i]
        if x < xp[0]:
            j = -1
        elif x > xp[n - 1]:
            j = n
        else:
            lo, hi = 0, n - 1
            while lo < hi:
                mid = (lo + hi + 1) // 2
                if xp[mid] <= x:
                    lo = mid
                else:
                    hi = mid - 1
            j = lo
        for k in range(m):
            if j == -1:
                out[i, k] = fp[0, k]
            elif j >= n - 1:
                out[i, k] = fp[n - 1, k]
            elif xp[j] == x:
                out[i, k] = fp[j, k]
            else:
                slope = (fp[j + 1, k] - fp[j, k]) / (xp[j + 1] - xp[j])
                out[i, k] = slope * (x - xp[j]) + fp[j, k]
    return out


@numba.njit(**JIT)
def ar1_step(xi, sig, scale, e_last, rho, t_last, grid_t, query_t):
    """One steady-state stretch of :meth:`fusion.localization.LocalizationError.sample`:
    ``err = ar1(xi * sig * scale, rho * e_last, -rho)`` (products left to right, as numpy
    evaluates them), then :func:`interp_columns` at ``query_t`` over the grid with the
    previous stretch's last point ``(t_last, e_last)`` in front."""
    n, m = xi.shape
    x = np.empty((n, m))
    for i in range(n):
        for k in range(m):
            x[i, k] = xi[i, k] * sig[k] * scale
    z0 = np.empty(m)
    for k in range(m):
        z0[k] = rho * e_last[k]
    err = ar1(x, z0, -rho)
    tt = np.empty(n + 1)
    tt[0] = t_last
    tt[1:] = grid_t
    ee = np.empty((n + 1, m))
    ee[0] = e_last
    ee[1:] = err
    return err, interp_columns(query_t, tt, ee)
