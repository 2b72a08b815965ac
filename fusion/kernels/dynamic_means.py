"""Dynamic Means over a batch of frames in one compiled call.

:func:`dm_frames` is :meth:`fusion.dynamic_means.DynamicMeans.step` (with
:func:`~fusion.dynamic_means.dynamic_means_step`, :func:`~fusion.dynamic_means.end_of_step`
and the alpha-beta filter) applied frame after frame, statement by statement in the same
arithmetic order, so that it returns the same bits; see :mod:`fusion.kernels` for the rules.
"""

from __future__ import annotations

import numba
import numpy as np

from fusion.kernels.common import JIT, c_pow, pairwise_sum


@numba.njit(**JIT)
def _centres(lab, sums, counts, gamma, phi, k_old, k):
    """``fusion.dynamic_means._centres``: accumulation in blob order like ``np.bincount``."""
    n = np.zeros(k)
    sx = np.zeros(k)
    sy = np.zeros(k)
    for i in range(len(lab)):
        j = lab[i]
        n[j] += counts[i]
        sx[j] += sums[i, 0]
        sy[j] += sums[i, 1]
    theta = np.empty((k, 2))
    for j in range(k):
        den = n[j]
        x = sx[j]
        y = sy[j]
        if j < k_old:
            den += gamma[j]
            x += gamma[j] * phi[j, 0]
            y += gamma[j] * phi[j, 1]
        if not den > 0:
            den = 1.0
        theta[j, 0] = x / den
        theta[j, 1] = y / den
    return theta, n


@numba.njit(**JIT)
def _objective(lab, sums, counts, sse, theta, gamma, phi, age, q, lam, k_old):
    """``fusion.dynamic_means._objective`` (``np.sum`` pairwise, ``np.dot`` by BLAS)."""
    k = len(theta)
    if k == 0:
        return 0.0
    m = len(lab)
    v = np.empty(m)
    for i in range(m):
        dx = sums[i, 0] / counts[i] - theta[lab[i], 0]
        dy = sums[i, 1] / counts[i] - theta[lab[i], 1]
        v[i] = dx * dx + dy * dy
    within = pairwise_sum(sse, 0, m) + np.dot(counts, v)
    used = np.zeros(k, np.bool_)
    for i in range(m):
        used[lab[i]] = True
    n_new = 0
    for j in range(k_old, k):
        n_new += used[j]
    obj = within + lam * n_new
    if k_old:
        terms = np.empty(k_old)
        n_old = 0
        for j in range(k_old):
            if used[j]:
                dx = theta[j, 0] - phi[j, 0]
                dy = theta[j, 1] - phi[j, 1]
                terms[n_old] = q * age[j] + gamma[j] * (dx * dx + dy * dy)
                n_old += 1
        if n_old:
            obj += pairwise_sum(terms, 0, n_old)
    return obj


@numba.njit(**JIT)
def _step(sums, counts, sse, phi, weight, age, lam, q, tau, max_iterations, obj_tol, two):
    """``fusion.dynamic_means.dynamic_means_step`` for one frame with at least one blob."""
    m = len(counts)
    k_old = len(phi)
    gamma = np.empty(k_old)
    for j in range(k_old):
        gamma[j] = 1.0 / (1.0 / weight[j] + age[j] * tau)
    ybar = np.empty((m, 2))
    for i in range(m):
        ybar[i, 0] = sums[i, 0] / counts[i]
        ybar[i, 1] = sums[i, 1] / counts[i]
    lab = np.zeros(m, np.int64)
    born = np.ones(m, np.bool_)
    g_n = np.empty((m, k_old))
    if k_old:
        for i in range(m):
            cn = counts[i]
            best = np.inf
            jb = 0
            for j in range(k_old):
                g = gamma[j] * cn / (gamma[j] + cn)
                g_n[i, j] = g
                dx = ybar[i, 0] - phi[j, 0]
                dy = ybar[i, 1] - phi[j, 1]
                c = g * (dx * dx + dy * dy) + q * age[j]
                if c < best or j == 0:
                    best = c
                    jb = j
            lab[i] = jb
            born[i] = best >= lam
    # Births in scan order, with Python-float arithmetic as in the reference (``**`` is pow).
    nsx = np.empty(m)
    nsy = np.empty(m)
    ncnt = np.empty(m)
    nb = 0
    for i in range(m):
        if not born[i]:
            continue
        yx = ybar[i, 0]
        yy = ybar[i, 1]
        c = counts[i]
        j_best = -1
        c_best = lam
        for j in range(nb):
            mx = nsx[j] / ncnt[j]
            my = nsy[j] / ncnt[j]
            cst = c * (c_pow(yx - mx, two) + c_pow(yy - my, two))
            if cst < c_best:
                j_best = j
                c_best = cst
        if j_best < 0:
            nsx[nb] = sums[i, 0]
            nsy[nb] = sums[i, 1]
            ncnt[nb] = c
            j_best = nb
            nb += 1
        else:
            nsx[j_best] += sums[i, 0]
            nsy[j_best] += sums[i, 1]
            ncnt[j_best] += c
        lab[i] = k_old + j_best
    k = k_old + nb
    theta, n = _centres(lab, sums, counts, gamma, phi, k_old, k)
    have_obj = False
    obj = 0.0
    for _ in range(max_iterations - 1):
        new_lab = np.empty(m, np.int64)
        fresh = np.zeros(m, np.bool_)
        n_fresh = 0
        for i in range(m):
            cn = counts[i]
            best = np.inf
            jb = 0
            for j in range(k):
                dx = ybar[i, 0] - theta[j, 0]
                dy = ybar[i, 1] - theta[j, 1]
                d2 = dx * dx + dy * dy
                if n[j] > 0:
                    c = cn * d2
                elif j < k_old:
                    c = g_n[i, j] * d2 + q * age[j]
                else:
                    c = np.inf
                if c < best or j == 0:
                    best = c
                    jb = j
            new_lab[i] = jb
            if best > lam:
                fresh[i] = True
        for i in range(m):
            if fresh[i]:
                new_lab[i] = k + n_fresh
                n_fresh += 1
        same = True
        for i in range(m):
            if new_lab[i] != lab[i]:
                same = False
                break
        if same:
            break
        # Compact new-cluster labels.
        k2 = k + n_fresh
        used = np.zeros(k2, np.bool_)
        used[:k_old] = True
        for i in range(m):
            used[new_lab[i]] = True
        remap = np.empty(k2, np.int64)
        kc = 0
        for j in range(k2):
            kc += used[j]
            remap[j] = kc - 1
        cand = np.empty(m, np.int64)
        for i in range(m):
            cand[i] = remap[new_lab[i]]
        th2, n2 = _centres(cand, sums, counts, gamma, phi, k_old, kc)
        if not have_obj:
            obj = _objective(lab, sums, counts, sse, theta, gamma, phi, age, q, lam, k_old)
            have_obj = True
        obj2 = _objective(cand, sums, counts, sse, th2, gamma, phi, age, q, lam, k_old)
        if obj2 >= obj - obj_tol:
            break
        lab = cand
        theta = th2
        n = n2
        k = kc
        obj = obj2
    return lab, theta, n


@numba.njit(**JIT)
def dm_frames(frame_t, bounds, sums, counts, sse, ids, phi, weight, age, filt, next_id,
              lam, q, tau, t_q, max_iterations, alpha, beta, obj_tol, min_dt, two):
    """Cluster frames ``f`` (blobs ``bounds[f]:bounds[f+1]``) one after another.

    Parameters
    ----------
    frame_t : (F,) float array
        Frame times (s).
    bounds : (F + 1,) int array
        Blob ranges of the frames.
    sums, counts, sse : (P, 2), (P,), (P,) float arrays
        Blobs (single points: the point, 1, 0).
    ids, phi, weight, age, filt : arrays of the K old clusters
        State before the first frame (``ClusterState`` fields and the filter rows
        ``x, y, vx, vy, t_last``).
    next_id : int
        First unused cluster id.
    lam, q, tau, t_q, max_iterations, alpha, beta : Dynamic Means and filter parameters
    obj_tol, min_dt : float
        The reference's objective tolerance and alpha-beta time floor.
    two : float
        2.0, passed at run time (see :func:`fusion.kernels.common.c_pow`).

    Returns
    -------
    ids, phi, weight, age, filt, next_id
        State after the last frame.
    row_frame, row_id : (R,) int arrays
        Frame (index into ``frame_t``) and id of every cluster observed in a frame, frames in
        order and ids ascending within a frame.
    row_xy, row_vxy : (R, 2) float arrays
        Filtered centre (m) and velocity (m/s).
    row_n : (R,) float array
        Points of the cluster in that frame.
    """
    nf = len(frame_t)
    cap = max(16, len(counts) + 4 * nf)
    row_frame = np.empty(cap, np.int64)
    row_id = np.empty(cap, np.int64)
    row_xy = np.empty((cap, 2))
    row_vxy = np.empty((cap, 2))
    row_n = np.empty(cap)
    r = 0
    for f in range(nf):
        t_s = frame_t[f]
        a = bounds[f]
        b = bounds[f + 1]
        k_old = len(ids)
        if b == a:
            # Nothing seen: clusters age and may die.
            keep = np.empty(k_old, np.bool_)
            for j in range(k_old):
                keep[j] = age[j] + 1.0 <= t_q
            age = age[keep] + 1.0
            ids = ids[keep]
            phi = phi[keep]
            weight = weight[keep]
            filt = filt[keep]
            continue
        _, theta, n = _step(sums[a:b], counts[a:b], sse[a:b], phi, weight, age, lam, q,
                            tau, max_iterations, obj_tol, two)
        k = len(theta)
        n_new = k - k_old
        # End of step: weights, ages, deaths.
        w = np.empty(k)
        ag = np.empty(k)
        nid = np.empty(k, np.int64)
        for j in range(k):
            if j < k_old:
                if n[j] > 0:
                    gamma = 1.0 / (1.0 / weight[j] + age[j] * tau)
                    w[j] = gamma + n[j]
                else:
                    w[j] = weight[j]
                ag[j] = age[j] + 1.0
                nid[j] = ids[j]
            else:
                w[j] = n[j]
                ag[j] = 1.0
                nid[j] = next_id + (j - k_old)
            if n[j] > 0:
                ag[j] = 1.0
        next_id += n_new
        # Alpha-beta filter: observed old clusters are corrected, new ones start at rest.
        fl = np.empty((k, 5))
        for j in range(k):
            if j < k_old:
                for c in range(5):
                    fl[j, c] = filt[j, c]
                if n[j] > 0:
                    dt = t_s - fl[j, 4]
                    if not dt >= min_dt:
                        dt = min_dt
                    px = fl[j, 0] + dt * fl[j, 2]
                    py = fl[j, 1] + dt * fl[j, 3]
                    rx = theta[j, 0] - px
                    ry = theta[j, 1] - py
                    fl[j, 0] = px + alpha * rx
                    fl[j, 1] = py + alpha * ry
                    g = beta / dt
                    fl[j, 2] = fl[j, 2] + g * rx
                    fl[j, 3] = fl[j, 3] + g * ry
            else:
                fl[j, 0] = theta[j, 0]
                fl[j, 1] = theta[j, 1]
                fl[j, 2] = 0.0
                fl[j, 3] = 0.0
                fl[j, 4] = t_s
            if n[j] > 0:
                fl[j, 4] = t_s
        # Observed clusters of this frame.
        for j in range(k):
            if n[j] > 0:
                if r == cap:
                    cap *= 2
                    row_frame = _grow_i(row_frame, cap)
                    row_id = _grow_i(row_id, cap)
                    row_xy = _grow_2(row_xy, cap)
                    row_vxy = _grow_2(row_vxy, cap)
                    row_n = _grow_f(row_n, cap)
                row_frame[r] = f
                row_id[r] = nid[j]
                row_xy[r, 0] = fl[j, 0]
                row_xy[r, 1] = fl[j, 1]
                row_vxy[r, 0] = fl[j, 2]
                row_vxy[r, 1] = fl[j, 3]
                row_n[r] = n[j]
                r += 1
        alive = np.empty(k, np.bool_)
        for j in range(k):
            alive[j] = (ag[j] <= t_q) and (w[j] > 0)
        ids = nid[alive]
        phi = theta[alive]
        weight = w[alive]
        age = ag[alive]
        filt = fl[alive]
    return (ids, phi, weight, age, filt, next_id, row_frame[:r], row_id[:r], row_xy[:r],
            row_vxy[:r], row_n[:r])


@numba.njit(**JIT)
def _grow_i(a, cap):
    out = np.empty(cap, np.int64)
    out[: len(a)] = a
    return out


@numba.njit(**JIT)
def _grow_f(a, cap):
    out = np.empty(cap)
    out[: len(a)] = a
    return out


@numba.njit(**JIT)
def _grow_2(a, cap):
    out = np.empty((cap, 2))
    out[: len(a)] = a
    return out
