"""Map matching of track points to directed links (issue point 3).

A point matches a link when its distance to the link's centre line is within
``lateral_tolerance_m``, its velocity points along the link's direction within
``heading_tolerance_deg`` and its speed along the link is at least ``min_speed_mps``.
Among matching links the nearest wins (ties: network order). Matching is per point, so a
track that walks through a node onto the next link is matched to that link as soon as its
heading and position agree with it. Points whose projection lies before the start or past
the end of a link are not on it (a walker enters a link at arclength 0).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely

from observer.config import ObserverConfig
from observer.geometry import LinkGeometry


@dataclass(frozen=True)
class Matches:
    """Result of :func:`match_points` for P points.

    Attributes
    ----------
    link : ndarray of int, shape (P,)
        Link index, -1 when unmatched.
    s_m : ndarray, shape (P,)
        Arclength of the projection along the matched link (m; NaN when unmatched).
    speed_mps : ndarray, shape (P,)
        Velocity component along the matched link (m/s; NaN when unmatched).
    near : ndarray of bool, shape (P,)
        Whether the point is within the lateral tolerance of any link (whatever its heading).
    """

    link: np.ndarray
    s_m: np.ndarray
    speed_mps: np.ndarray
    near: np.ndarray


def match_points(
    geom: LinkGeometry, xy: np.ndarray, vel: np.ndarray, cfg: ObserverConfig
) -> Matches:
    """Match points with velocities to links.

    Parameters
    ----------
    geom : LinkGeometry
    xy : ndarray, shape (P, 2)
        Positions (m).
    vel : ndarray, shape (P, 2)
        Velocities (m/s); NaN rows never match.
    cfg : ObserverConfig
        Uses lateral_tolerance_m, heading_tolerance_deg, min_speed_mps.

    Returns
    -------
    Matches
    """
    xy = np.asarray(xy, float).reshape(-1, 2)
    vel = np.asarray(vel, float).reshape(-1, 2)
    p = len(xy)
    link = np.full(p, -1, dtype=np.int64)
    s_out = np.full(p, np.nan)
    v_out = np.full(p, np.nan)
    near = np.zeros(p, dtype=bool)
    if p == 0:
        return Matches(link, s_out, v_out, near)
    cfg = cfg.for_network(None)  # fields left None take their network-free defaults
    tol = cfg.lateral_tolerance_m
    pi, si = geom.tree.query(shapely.points(xy), predicate="dwithin", distance=tol)
    if len(pi) == 0:
        return Matches(link, s_out, v_out, near)
    near[pi] = True
    a = geom.seg_a[si]
    e = geom.seg_e[si]
    ln = geom.seg_len[si]
    d = xy[pi] - a
    u = np.einsum("ij,ij->i", d, e) / (ln * ln)
    outside = (geom.seg_first[si] & (u < 0)) | (geom.seg_last[si] & (u > 1))
    uc = np.clip(u, 0.0, 1.0)
    foot = a + uc[:, None] * e
    dist = np.hypot(*(xy[pi] - foot).T)
    unit = e / ln[:, None]
    v = vel[pi]
    along = np.einsum("ij,ij->i", v, unit)
    speed = np.hypot(v[:, 0], v[:, 1])
    with np.errstate(invalid="ignore", divide="ignore"):
        cosang = along / speed
    ok = (
        ~outside & (dist <= tol) & np.isfinite(along)
        & (along >= cfg.min_speed_mps) & (cosang >= np.cos(np.radians(cfg.heading_tolerance_deg)))
    )
    if not ok.any():
        return Matches(link, s_out, v_out, near)
    pi, si, dist, uc, along = pi[ok], si[ok], dist[ok], uc[ok], along[ok]
    lk = geom.seg_link[si]
    order = np.lexsort((si, lk, dist, pi))
    pi, si, uc, along, lk = pi[order], si[order], uc[order], along[order], lk[order]
    first = np.concatenate([[True], pi[1:] != pi[:-1]])
    pi, si, uc, along, lk = pi[first], si[first], uc[first], along[first], lk[first]
    link[pi] = lk
    s_out[pi] = geom.seg_s0[si] + uc * geom.seg_len[si]
    v_out[pi] = along
    return Matches(link, s_out, v_out, near)
