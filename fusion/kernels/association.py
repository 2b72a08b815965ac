"""Box-cluster pairs and their alignment distances in compiled loops (same values as
:func:`fusion.association.pair_boxes_with_clusters`,
:func:`fusion.association.alignment_distance` and :func:`fusion.association.centre_distance`;
numpy evaluates the arc tangents and sines)."""

from __future__ import annotations

import math

import numba
import numpy as np

from fusion.kernels.common import JIT


@numba.njit(**JIT)
def _wrap(a):
    return (a + np.pi) % (2.0 * np.pi) - np.pi


@numba.njit(**JIT)
def pair_vectors(box_group, cluster_group, origin_xy, cluster_xy, halfwidth_m):
    """Every (box, cluster) pair of a group (``cluster_group`` ascending), sorted by box,
    with the offset, range and ``min(1, halfwidth / range)`` of each."""
    nb, nc = len(box_group), len(cluster_group)
    lo = np.empty(nb, np.int64)
    hi = np.empty(nb, np.int64)
    n = 0
    for b in range(nb):
        g = box_group[b]
        a, z = 0, nc
        while a < z:
            m = (a + z) // 2
            if cluster_group[m] < g:
                a = m + 1
            else:
                z = m
        lo[b] = a
        z = nc
        while a < z:
            m = (a + z) // 2
            if cluster_group[m] <= g:
                a = m + 1
            else:
                z = m
        hi[b] = a
        n += hi[b] - lo[b]
    bi = np.empty(n, np.int64)
    ci = np.empty(n, np.int64)
    vx = np.empty(n)
    vy = np.empty(n)
    r = np.empty(n)
    ratio = np.empty(n)
    k = 0
    for b in range(nb):
        for c in range(lo[b], hi[b]):
            bi[k] = b
            ci[k] = c
            vx[k] = cluster_xy[c, 0] - origin_xy[b, 0]
            vy[k] = cluster_xy[c, 1] - origin_xy[b, 1]
            r[k] = math.hypot(vx[k], vy[k])
            ratio[k] = min(1.0, halfwidth_m / max(r[k], 1e-9))
            k += 1
    return bi, ci, vx, vy, r, ratio


@numba.njit(**JIT)
def pair_distance(bi, ci, bearing_rad, atan, asin, r, max_range_m, box_step):
    """Pairs within ``max_range_m``: box, cluster, summed angular distance ``d`` (rad) and
    the output step of the box."""
    n = 0
    for k in range(len(bi)):
        n += r[k] <= max_range_m
    ob = np.empty(n, np.int64)
    oc = np.empty(n, np.int64)
    d = np.empty(n)
    step = np.empty(n, np.int64)
    q = 0
    for k in range(len(bi)):
        if not r[k] <= max_range_m:
            continue
        b = bi[k]
        dl = abs(_wrap(bearing_rad[b, 0] - (atan[k] + asin[k])))
        dm = abs(_wrap(bearing_rad[b, 1] - atan[k]))
        dr = abs(_wrap(bearing_rad[b, 2] - (atan[k] - asin[k])))
        ob[q] = b
        oc[q] = ci[k]
        d[q] = dl + dm + dr
        step[q] = box_step[b]
        q += 1
    return ob, oc, d, step


@numba.njit(**JIT)
def pair_centre_distance(bi, ci, bearing_rad, atan, r, max_range_m):
    """Summed angular distance between each box vector and the cluster centre's bearing
    (rad), for the pairs :func:`pair_distance` keeps (within ``max_range_m``), in its order."""
    n = 0
    for k in range(len(bi)):
        n += r[k] <= max_range_m
    d = np.empty(n)
    q = 0
    for k in range(len(bi)):
        if not r[k] <= max_range_m:
            continue
        b = bi[k]
        d[q] = (abs(_wrap(bearing_rad[b, 0] - atan[k])) + abs(_wrap(bearing_rad[b, 1] - atan[k]))
                + abs(_wrap(bearing_rad[b, 2] - atan[k])))
        q += 1
    return d
