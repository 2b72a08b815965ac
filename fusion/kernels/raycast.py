"""LIDAR scans in compiled loops: :func:`fusion.raycast.cast_scans` without the flat arrays.

The reference builds every (frame, beam, primitive) candidate as a flat numpy array and takes
the nearest hit per beam with ``np.minimum.at``. :func:`cast_scans` here walks the same
candidates in the same order and keeps the nearest hit per beam on the fly (on a tie the
later candidate's label wins, as in the reference). The arc tangents, arc sines and
hypotenuses of the culling step are numpy's (evaluated between the two kernels), so every
intermediate value is the reference's, bit for bit.
"""

from __future__ import annotations

import math

import numba
import numpy as np

from fusion.kernels.common import JIT

_TWO_PI = 2.0 * np.pi


@numba.njit(**JIT)
def _wrap(a):
    return (a + np.pi) % _TWO_PI - np.pi


@numba.njit(**JIT)
def _near_segments(sxy, seg, max_range_m, one_sided, eps):
    """(frame, segment) pairs within range and facing the sensor, frame-major like
    ``np.nonzero``; with the vectors to both ends for numpy's ``arctan2``."""
    nf, ns = len(sxy), len(seg)
    cap = nf * ns
    f_idx = np.empty(cap, np.int64)
    s_idx = np.empty(cap, np.int64)
    r2 = max_range_m * max_range_m
    n = 0
    for f in range(nf):
        for s in range(ns):
            ax, ay, bx, by = seg[s, 0], seg[s, 1], seg[s, 2], seg[s, 3]
            ex = bx - ax
            ey = by - ay
            el2 = ex * ex + ey * ey
            if not el2 >= eps:
                el2 = eps
            px = sxy[f, 0] - ax
            py = sxy[f, 1] - ay
            u = (px * ex + py * ey) / el2
            u = min(max(u, 0.0), 1.0)
            qx = px - u * ex
            qy = py - u * ey
            if not qx * qx + qy * qy <= r2:
                continue
            if one_sided[s] and not (ex * py - ey * px) < 0.0:
                continue
            f_idx[n] = f
            s_idx[n] = s
            n += 1
    f_idx = f_idx[:n]
    s_idx = s_idx[:n]
    d = np.empty((4, n))
    for i in range(n):
        f, s = f_idx[i], s_idx[i]
        d[0, i] = seg[s, 1] - sxy[f, 1]
        d[1, i] = seg[s, 0] - sxy[f, 0]
        d[2, i] = seg[s, 3] - sxy[f, 1]
        d[3, i] = seg[s, 2] - sxy[f, 0]
    return f_idx, s_idx, d


@numba.njit(**JIT)
def _circle_pairs(sxy, cir, circle_frame):
    """(frame, circle) pairs: global circles in every frame (frame-major), then each
    per-frame circle in its frame; with the centre offsets for numpy's ``hypot``/``arctan2``."""
    nf = len(sxy)
    n_glob = 0
    for c in range(len(cir)):
        n_glob += circle_frame[c] < 0
    n = nf * n_glob + (len(cir) - n_glob)
    f_idx = np.empty(n, np.int64)
    c_idx = np.empty(n, np.int64)
    i = 0
    for f in range(nf):
        for c in range(len(cir)):
            if circle_frame[c] < 0:
                f_idx[i] = f
                c_idx[i] = c
                i += 1
    for c in range(len(cir)):
        if circle_frame[c] >= 0:
            f_idx[i] = circle_frame[c]
            c_idx[i] = c
            i += 1
    d = np.empty((3, n))
    for i in range(n):
        f, c = f_idx[i], c_idx[i]
        d[0, i] = cir[c, 0] - sxy[f, 0]
        d[1, i] = cir[c, 1] - sxy[f, 1]
        d[2, i] = cir[c, 2]
    return f_idx, c_idx, d


@numba.njit(**JIT)
def _segment_t(ox, oy, dx, dy, ax, ay, bx, by, eps):
    ex = bx - ax
    ey = by - ay
    den = dx * ey - dy * ex
    if not abs(den) > eps:
        return np.inf
    aox = ax - ox
    aoy = ay - oy
    t = (aox * ey - aoy * ex) / den
    u = (aox * dy - aoy * dx) / den
    if t >= 0.0 and u >= 0.0 and u <= 1.0:
        return t
    return np.inf


@numba.njit(**JIT)
def _circle_t(ox, oy, dx, dy, cx, cy, r):
    mx = ox - cx
    my = oy - cy
    b = mx * dx + my * dy
    c = mx * mx + my * my - r * r
    disc = b * b - c
    if not disc >= 0.0:
        return np.inf
    s = math.sqrt(disc)
    t = -b - s
    if not t >= 0.0:
        t = -b + s
    if t >= 0.0:
        return t
    return np.inf


@numba.njit(**JIT)
def _beams(lo, hi, start_rad, step_rad, n_beams, tol):
    """Beam range of an interval as ``fusion.raycast._intervals_to_pairs`` (-1, -2: none)."""
    i0 = math.ceil((lo - start_rad) / step_rad - tol) - 1
    i1 = math.floor((hi - start_rad) / step_rad + tol) + 1
    i0 = min(max(i0, 0), n_beams - 1)
    i1 = min(max(i1, 0), n_beams - 1)
    if (i1 >= i0) and (hi >= start_rad - step_rad) and (lo <= start_rad + n_beams * step_rad):
        return i0, i1
    return -1, -2


@numba.njit(**JIT)
def _test_interval(f, g, p, lo, hi, sxy, syaw, start_rad, step_rad, n_beams, max_range_m, seg,
                   cir, ns, tol, eps, cos_t, sin_t, done, rng, lab):
    i0, i1 = _beams(lo, hi, start_rad, step_rad, n_beams, tol)
    ox = sxy[f, 0]
    oy = sxy[f, 1]
    for b in range(i0, i1 + 1):
        # Beam directions are shared by the frames of one heading (row g of the tables).
        if not done[g, b]:
            ang = syaw[f] + (start_rad + b * step_rad)
            cos_t[g, b] = math.cos(ang)
            sin_t[g, b] = math.sin(ang)
            done[g, b] = True
        dx = cos_t[g, b]
        dy = sin_t[g, b]
        if p < ns:
            t = _segment_t(ox, oy, dx, dy, seg[p, 0], seg[p, 1], seg[p, 2], seg[p, 3], eps)
        else:
            c = p - ns
            t = _circle_t(ox, oy, dx, dy, cir[c, 0], cir[c, 1], cir[c, 2])
        if t <= max_range_m:
            if t < rng[f, b]:
                rng[f, b] = t
                lab[f, b] = p
            elif t == rng[f, b]:
                lab[f, b] = p


@numba.njit(**JIT)
def _heading_groups(yaw_bits):
    """Group of each frame: frames whose headings have the same bits share one (a vehicle
    driving straight keeps its yaw exactly, frame after frame); and the number of groups."""
    nf = len(yaw_bits)
    grp = np.empty(nf, np.int64)
    ng = 0
    for f in range(nf):
        g = -1
        if f and yaw_bits[f] == yaw_bits[f - 1]:
            g = grp[f - 1]
        else:
            for h in range(f):
                if yaw_bits[h] == yaw_bits[f]:
                    g = grp[h]
                    break
        if g < 0:
            g = ng
            ng += 1
        grp[f] = g
    return grp, ng


@numba.njit(**JIT)
def _cast(sxy, syaw, yaw_bits, start_rad, step_rad, n_beams, max_range_m, seg, cir, seg_f,
          seg_s, seg_at0, seg_at1, cir_f, cir_c, cir_dist, cir_at, cir_asin, no_hit, tol, eps):
    """Nearest hit per beam over the culled segment and circle pairs (reference order).

    A beam's direction ``(cos, sin)(yaw + beam angle)`` is computed once per heading: frames
    whose yaw has the same bits (``yaw_bits``, the yaws viewed as integers) have the same
    beam angles, bit for bit, and so the same directions.
    """
    nf = len(sxy)
    ns = len(seg)
    rng = np.full((nf, n_beams), np.inf)
    lab = np.full((nf, n_beams), no_hit, np.int64)
    grp, ng = _heading_groups(yaw_bits)
    cos_t = np.empty((ng, n_beams))
    sin_t = np.empty((ng, n_beams))
    done = np.zeros((ng, n_beams), np.bool_)
    # Segments: angular interval of both ends, swapped when it wraps through +-pi.
    m = len(seg_f)
    s_lo = np.empty(m)
    s_hi = np.empty(m)
    for i in range(m):
        yaw = syaw[seg_f[i]]
        a0 = _wrap(seg_at0[i] - yaw)
        a1 = _wrap(seg_at1[i] - yaw)
        lo = min(a0, a1)
        hi = max(a0, a1)
        if hi - lo > np.pi:
            lo, hi = hi, lo
        s_lo[i] = lo
        s_hi[i] = hi
    # Circles within range: interval of the tangents, the full circle from inside.
    mc = len(cir_f)
    keep = np.zeros(mc, np.bool_)
    c_lo = np.empty(mc)
    c_hi = np.empty(mc)
    for i in range(mc):
        c = cir_c[i]
        r = cir[c, 2]
        dist = cir_dist[i]
        if not dist - r <= max_range_m:
            continue
        keep[i] = True
        bear = _wrap(cir_at[i] - syaw[cir_f[i]])
        if dist <= r:
            c_lo[i] = -np.pi
            c_hi[i] = np.pi
        else:
            half = cir_asin[i]
            c_lo[i] = _wrap(bear - half)
            c_hi[i] = _wrap(bear + half)
    # Candidates in the reference's order: per primitive kind, the unwrapped intervals, then
    # the first and the second part of the wrapped ones.
    for kind in range(2):
        n = m if kind == 0 else mc
        for part in range(3):
            for i in range(n):
                if kind == 0:
                    f, p, lo, hi = seg_f[i], seg_s[i], s_lo[i], s_hi[i]
                else:
                    if not keep[i]:
                        continue
                    f, p, lo, hi = cir_f[i], cir_c[i] + ns, c_lo[i], c_hi[i]
                wrapped = lo > hi
                if part == 0:
                    if wrapped:
                        continue
                elif not wrapped:
                    continue
                elif part == 1:
                    hi = np.pi
                else:
                    lo = -np.pi
                _test_interval(f, grp[f], p, lo, hi, sxy, syaw, start_rad, step_rad, n_beams,
                               max_range_m, seg, cir, ns, tol, eps, cos_t, sin_t, done, rng,
                               lab)
    return rng, lab


def cast_scans(
    sensor_xy: np.ndarray,
    sensor_yaw: np.ndarray,
    start_rad: float,
    step_rad: float,
    n_beams: int,
    max_range_m: float,
    segments: np.ndarray,
    circles: np.ndarray,
    circle_frame: np.ndarray | None = None,
    segment_one_sided: np.ndarray | None = None,
) -> tuple[np.ndarray, np.ndarray]:
    """:func:`fusion.raycast.cast_scans` (same parameters and results, bit for bit)."""
    from fusion.raycast import _BEAM_TOL, _EPS, NO_HIT

    sxy = np.ascontiguousarray(sensor_xy, np.float64).reshape(-1, 2)
    syaw = np.ascontiguousarray(sensor_yaw, np.float64).reshape(-1)
    seg = np.ascontiguousarray(segments, np.float64).reshape(-1, 4)
    cir = np.ascontiguousarray(circles, np.float64).reshape(-1, 3)
    nf = len(sxy)
    one = (np.zeros(len(seg), bool) if segment_one_sided is None
           else np.ascontiguousarray(segment_one_sided, bool))
    cf = (np.full(len(cir), -1, np.int64) if circle_frame is None
          else np.ascontiguousarray(circle_frame, np.int64))
    if nf and len(seg):
        seg_f, seg_s, d = _near_segments(sxy, seg, float(max_range_m), one, _EPS)
        at0 = np.arctan2(d[0], d[1])
        at1 = np.arctan2(d[2], d[3])
    else:
        seg_f = seg_s = np.zeros(0, np.int64)
        at0 = at1 = np.zeros(0)
    if nf and len(cir):
        cir_f, cir_c, d = _circle_pairs(sxy, cir, cf)
        dist = np.hypot(d[0], d[1])
        at = np.arctan2(d[1], d[0])
        asin = np.arcsin(np.minimum(1.0, d[2] / np.maximum(dist, _EPS)))
    else:
        cir_f = cir_c = np.zeros(0, np.int64)
        dist = at = asin = np.zeros(0)
    return _cast(sxy, syaw, syaw.view(np.int64), float(start_rad), float(step_rad),
                 int(n_beams), float(max_range_m), seg, cir, seg_f, seg_s, at0, at1, cir_f,
                 cir_c, dist, at, asin, NO_HIT, _BEAM_TOL, _EPS)
