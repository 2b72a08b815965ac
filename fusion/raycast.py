"""2D ray casting against segments and circles, vectorised over frames x beams x primitives.

Two functions:

- :func:`cast_rays` is the plain broadcast (every ray against every primitive). It is the
  reference the tests compare with analytic answers, and is fine for a few hundred rays.
- :func:`cast_scans` casts whole LIDAR scans for many frames at once. It culls first: a
  primitive is kept for a frame only if it lies within range, and then only the beams inside
  the angular interval it subtends from the sensor are tested (a wall 8 m away is tested by
  the ~360 beams that can see it, a pedestrian 20 m away by ~3). The surviving
  (frame, beam, primitive) pairs are one flat array; the nearest hit per ray is an unbuffered
  ``np.minimum.at``. Occlusion is therefore exact: every beam returns its first hit.

Ray: ``o + t d`` with ``|d| = 1`` and ``t >= 0`` (m). Segment ``a -> b``: ``e = b - a``,
``den = cross(d, e)``, ``t = cross(a - o, e) / den``, ``u = cross(a - o, d) / den``, hit if
``den != 0``, ``t >= 0`` and ``0 <= u <= 1``. Circle ``(c, r)``: ``m = o - c``, ``b = m.d``,
``D = b^2 - (m.m - r^2)``, hit if ``D >= 0`` at ``t = -b - sqrt(D)`` (``-b + sqrt(D)`` from
inside).
"""

from __future__ import annotations

import numpy as np

from fusion.frames import wrap_angle

#: Label of a beam that hit nothing within range.
NO_HIT = -1

#: Parallel-ray threshold of the segment test and floor of squared lengths and distances, so
#: degenerate geometry gives no hit instead of a division by zero.
_EPS = 1e-12
#: Beam indices of a culling interval are padded by this fraction of a beam (on top of one
#: whole beam each side, see :func:`_intervals_to_pairs`) against rounding in the division.
_BEAM_TOL = 1e-6


def _segment_t(ox, oy, dx, dy, ax, ay, bx, by):
    ex = bx - ax
    ey = by - ay
    den = dx * ey - dy * ex
    aox = ax - ox
    aoy = ay - oy
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (aox * ey - aoy * ex) / den
        u = (aox * dy - aoy * dx) / den
    ok = (np.abs(den) > _EPS) & (t >= 0.0) & (u >= 0.0) & (u <= 1.0)
    return np.where(ok, t, np.inf)


def _circle_t(ox, oy, dx, dy, cx, cy, r):
    mx = ox - cx
    my = oy - cy
    b = mx * dx + my * dy
    c = mx * mx + my * my - r * r
    disc = b * b - c
    with np.errstate(invalid="ignore"):
        s = np.sqrt(disc)
    t = -b - s
    t = np.where(t >= 0.0, t, -b + s)
    ok = (disc >= 0.0) & (t >= 0.0)
    return np.where(ok, t, np.inf)


def cast_rays(
    origins: np.ndarray,
    directions: np.ndarray,
    segments: np.ndarray,
    circles: np.ndarray,
    max_range_m: float = np.inf,
) -> tuple[np.ndarray, np.ndarray]:
    """Nearest hit of each ray among all primitives (plain broadcast, no culling).

    Parameters
    ----------
    origins : (n, 2) float array
        Ray origins (m).
    directions : (n, 2) float array
        Unit ray directions.
    segments : (s, 4) float array
        Segments ``ax, ay, bx, by`` (m).
    circles : (c, 3) float array
        Circles ``cx, cy, r`` (m).
    max_range_m : float
        Hits farther than this are not returns (m).

    Returns
    -------
    range_m : (n,) float array
        Distance to the first hit, ``inf`` where nothing is hit within range (m).
    label : (n,) int array
        Index of the hit primitive: ``0..s-1`` segments, ``s..s+c-1`` circles,
        :data:`NO_HIT` for no return.
    """
    o = np.asarray(origins, float).reshape(-1, 2)
    d = np.asarray(directions, float).reshape(-1, 2)
    seg = np.asarray(segments, float).reshape(-1, 4)
    cir = np.asarray(circles, float).reshape(-1, 3)
    ox, oy, dx, dy = (o[:, 0:1], o[:, 1:2], d[:, 0:1], d[:, 1:2])
    ts = _segment_t(ox, oy, dx, dy, seg[:, 0], seg[:, 1], seg[:, 2], seg[:, 3])
    tc = _circle_t(ox, oy, dx, dy, cir[:, 0], cir[:, 1], cir[:, 2])
    t = np.concatenate([ts, tc], axis=1)
    if t.shape[1] == 0:
        return np.full(len(o), np.inf), np.full(len(o), NO_HIT, dtype=np.int64)
    lab = np.argmin(t, axis=1)
    rng = t[np.arange(len(o)), lab]
    miss = ~np.isfinite(rng) | (rng > max_range_m)
    rng = np.where(miss, np.inf, rng)
    lab = np.where(miss, NO_HIT, lab).astype(np.int64)
    return rng, lab


def _intervals_to_pairs(
    frame: np.ndarray,
    prim: np.ndarray,
    lo: np.ndarray,
    hi: np.ndarray,
    start_rad: float,
    step_rad: float,
    n_beams: int,
) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Expand relative-angle intervals ``[lo, hi]`` (rad, no wrap) into (frame, beam, prim).

    The beams tested are those inside the interval plus one more on each side: culling only
    has to keep every beam that can hit, the exact intersection test decides.
    """
    i0 = np.ceil((lo - start_rad) / step_rad - _BEAM_TOL).astype(np.int64) - 1
    i1 = np.floor((hi - start_rad) / step_rad + _BEAM_TOL).astype(np.int64) + 1
    np.clip(i0, 0, n_beams - 1, out=i0)
    np.clip(i1, 0, n_beams - 1, out=i1)
    keep = (i1 >= i0) & (hi >= start_rad - step_rad) & (lo <= start_rad + n_beams * step_rad)
    i0, i1, frame, prim = i0[keep], i1[keep], frame[keep], prim[keep]
    counts = i1 - i0 + 1
    total = int(counts.sum())
    if total == 0:
        z = np.zeros(0, np.int64)
        return z, z, z
    offs = np.repeat(np.cumsum(counts) - counts, counts)
    beam = np.repeat(i0, counts) + (np.arange(total, dtype=np.int64) - offs)
    return np.repeat(frame, counts), beam, np.repeat(prim, counts)


def _split_wrapped(frame, prim, a_lo, a_hi):
    """Intervals given as (lo, hi) with lo possibly > hi meaning they wrap through +-pi."""
    wrap = a_lo > a_hi
    f = np.concatenate([frame[~wrap], frame[wrap], frame[wrap]])
    p = np.concatenate([prim[~wrap], prim[wrap], prim[wrap]])
    lo = np.concatenate([a_lo[~wrap], a_lo[wrap], np.full(int(wrap.sum()), -np.pi)])
    hi = np.concatenate([a_hi[~wrap], np.full(int(wrap.sum()), np.pi), a_hi[wrap]])
    return f, p, lo, hi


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
    """Cast full scans for ``f`` frames at once, culled by range and angle.

    Parameters
    ----------
    sensor_xy : (f, 2) float array
        Sensor position per frame (m).
    sensor_yaw : (f,) float array
        Sensor heading per frame (rad, CCW from +x).
    start_rad, step_rad : float
        Angle of beam 0 relative to the heading, and the beam spacing (rad); beam ``i`` points
        at ``yaw + start_rad + i * step_rad``.
    n_beams : int
        Beams per scan.
    max_range_m : float
        Maximum range (m); farther hits are no returns.
    segments : (s, 4) float array
        Static segments ``ax, ay, bx, by`` (m), shared by all frames.
    circles : (c, 3) float array
        Circles ``cx, cy, r`` (m).
    circle_frame : (c,) int array, optional
        Frame each circle exists in (moving objects); ``-1`` or None means every frame.
    segment_one_sided : (s,) bool array, optional
        Segments that are polygon edges oriented with the solid on their left (buildings): seen
        only from their right side, so back faces are culled without changing any answer.

    Returns
    -------
    range_m : (f, n_beams) float array
        First-hit distance per beam, ``inf`` for no return (m).
    label : (f, n_beams) int array
        ``0..s-1`` segment, ``s..s+c-1`` circle, :data:`NO_HIT` none.
    """
    sxy = np.asarray(sensor_xy, float).reshape(-1, 2)
    syaw = np.asarray(sensor_yaw, float).reshape(-1)
    nf = len(sxy)
    seg = np.asarray(segments, float).reshape(-1, 4)
    cir = np.asarray(circles, float).reshape(-1, 3)
    ns = len(seg)
    fr_parts, beam_parts, prim_parts = [], [], []

    if ns and nf:
        # Range cull: point-segment distance for every (frame, segment).
        ax, ay, bx, by = seg[:, 0], seg[:, 1], seg[:, 2], seg[:, 3]
        ex, ey = bx - ax, by - ay
        el2 = np.maximum(ex * ex + ey * ey, _EPS)
        px = sxy[:, 0:1] - ax
        py = sxy[:, 1:2] - ay
        u = np.clip((px * ex + py * ey) / el2, 0.0, 1.0)
        qx = px - u * ex
        qy = py - u * ey
        near = qx * qx + qy * qy <= max_range_m * max_range_m
        if segment_one_sided is not None:
            # Right side of a->b: cross(e, o - a) < 0.
            front = (ex * py - ey * px) < 0.0
            near &= front | ~np.asarray(segment_one_sided, bool)
        f_idx, s_idx = np.nonzero(near)
        if len(f_idx):
            ox, oy, yaw = sxy[f_idx, 0], sxy[f_idx, 1], syaw[f_idx]
            a0 = wrap_angle(np.arctan2(ay[s_idx] - oy, ax[s_idx] - ox) - yaw)
            a1 = wrap_angle(np.arctan2(by[s_idx] - oy, bx[s_idx] - ox) - yaw)
            lo = np.minimum(a0, a1)
            hi = np.maximum(a0, a1)
            # A segment not through the sensor subtends < pi: a wider gap means it wraps.
            wraps = hi - lo > np.pi
            lo, hi = np.where(wraps, hi, lo), np.where(wraps, lo, hi)
            f2, p2, lo2, hi2 = _split_wrapped(f_idx, s_idx, lo, hi)
            fb, bb, pb = _intervals_to_pairs(f2, p2, lo2, hi2, start_rad, step_rad, n_beams)
            fr_parts.append(fb)
            beam_parts.append(bb)
            prim_parts.append(pb)

    if len(cir) and nf:
        if circle_frame is None:
            circle_frame = np.full(len(cir), -1, np.int64)
        cf = np.asarray(circle_frame, np.int64)
        glob = cf < 0
        # Global circles: every frame; per-frame circles: their own frame only.
        gi = np.nonzero(glob)[0]
        f_g = np.repeat(np.arange(nf), len(gi))
        c_g = np.tile(gi, nf)
        li = np.nonzero(~glob)[0]
        f_idx = np.concatenate([f_g, cf[li]])
        c_idx = np.concatenate([c_g, li])
        dx = cir[c_idx, 0] - sxy[f_idx, 0]
        dy = cir[c_idx, 1] - sxy[f_idx, 1]
        dist = np.hypot(dx, dy)
        r = cir[c_idx, 2]
        keep = dist - r <= max_range_m
        f_idx, c_idx, dx, dy, dist, r = (f_idx[keep], c_idx[keep], dx[keep], dy[keep],
                                         dist[keep], r[keep])
        if len(f_idx):
            bear = wrap_angle(np.arctan2(dy, dx) - syaw[f_idx])
            inside = dist <= r
            half = np.where(inside, np.pi, np.arcsin(np.minimum(1.0, r / np.maximum(dist, _EPS))))
            lo = wrap_angle(bear - half)
            hi = wrap_angle(bear + half)
            lo = np.where(inside, -np.pi, lo)
            hi = np.where(inside, np.pi, hi)
            f2, p2, lo2, hi2 = _split_wrapped(f_idx, c_idx + ns, lo, hi)
            fb, bb, pb = _intervals_to_pairs(f2, p2, lo2, hi2, start_rad, step_rad, n_beams)
            fr_parts.append(fb)
            beam_parts.append(bb)
            prim_parts.append(pb)

    rng = np.full(nf * n_beams, np.inf)
    lab = np.full(nf * n_beams, NO_HIT, dtype=np.int64)
    if not fr_parts:
        return rng.reshape(nf, n_beams), lab.reshape(nf, n_beams)
    fr = np.concatenate(fr_parts)
    bm = np.concatenate(beam_parts)
    pr = np.concatenate(prim_parts)
    if len(fr) == 0:
        return rng.reshape(nf, n_beams), lab.reshape(nf, n_beams)
    ang = syaw[fr] + (start_rad + bm * step_rad)
    dx = np.cos(ang)
    dy = np.sin(ang)
    ox = sxy[fr, 0]
    oy = sxy[fr, 1]
    t = np.full(len(fr), np.inf)
    is_seg = pr < ns
    if is_seg.any():
        i = np.nonzero(is_seg)[0]
        s = seg[pr[i]]
        t[i] = _segment_t(ox[i], oy[i], dx[i], dy[i], s[:, 0], s[:, 1], s[:, 2], s[:, 3])
    if (~is_seg).any():
        i = np.nonzero(~is_seg)[0]
        c = cir[pr[i] - ns]
        t[i] = _circle_t(ox[i], oy[i], dx[i], dy[i], c[:, 0], c[:, 1], c[:, 2])
    key = fr * n_beams + bm
    ok = t <= max_range_m
    key, t, pr = key[ok], t[ok], pr[ok]
    np.minimum.at(rng, key, t)
    win = t == rng[key]
    lab[key[win]] = pr[win]
    return rng.reshape(nf, n_beams), lab.reshape(nf, n_beams)
