r"""Map matching of track points to directed links, and how stopped walkers enter.

A point matches a link when its distance to the link's centre line is within the link's
lateral tolerance, its velocity points along the link's direction within
``heading_tolerance_deg`` and its speed along the link is at least ``min_speed_mps`` (and,
with a speed gate ``max_speed_mps``, its speed is at most that: faster objects are cyclists).
Among matching links the nearest wins (ties: network order). Matching is per point, so a
track that walks through a node onto the next link is matched to that link as soon as its
heading and position agree with it. Points whose projection lies before the start or past
the end of a link are not on it (a walker enters a link at arclength 0).

Stopped and slow walkers
------------------------
A person standing still has no direction of travel, so it cannot be assigned to ``A->B``
rather than ``B->A`` from the point alone, and its speed is 0. The rule: a point slower than
``min_speed_mps`` = v_s along its link is *not matched*; it enters neither a window's count
nor the snapshot speeds. Why that is unbiased: let a walker's instantaneous speed be v(s) at
time s, and call it moving while v >= v_s. A stretch of length d observed at time t counts
the moving walkers in it. By Campbell's theorem over the Poisson entry process,

    E[n_moving(t)]            = lambda * E[ time a walker spends moving inside the stretch ],
    E[sum of their speeds(t)] = lambda * E[ distance it covers moving inside the stretch ].

A walker that pauses for D seconds covers the same distance d while moving and spends the
same moving time d / v in the stretch as one that does not pause; only its standing time
grows, and that time is not counted. So both identities, hence the exposure derivation in
:mod:`observer.exposure`, hold with the moving walkers alone: the space-mean speed of the
moving snapshots is d / E[moving time], and lambda_hat = N_c v_hat / sum d_i stays
unbiased whatever the pause durations and where they happen. Counting the stopped walkers
(with speed 0 in the snapshot mean) would be unbiased as well, but needs their direction
and counts one pause in several windows, which only adds variance. The only loss is the
distance walked slower than v_s (accelerating from or braking to a pause): about
v_s^2 / (2 a) ~ 1 cm per pause at a = 2 m/s^2, negligible against a link's length. Slow
walkers (v >= v_s) are ordinary walkers: matched with their own speed, and their slowness
is exactly what the snapshot average weighs in. Counts and snapshot speeds use the same
points, so any smoothing of the velocities (the central difference of tracks without
velocities) moves both together and cancels in lambda_hat = N_c * v_hat / sum d_i.

What the estimate really rests on is the *distance* walked inside the observed stretches
(the sum of snapshot speeds): a person who adds count but no distance changes N_c and the
snapshot count alike. The one thing that biases it is a stander carried at a walking speed
(a tracker that holds a stopped person's last velocity): distance never walked. Measured on
synthetic logs where half the walkers stop for 10-60 s: +21 % (tests/observer/test_stops.py
with such standers counted at 1.4 m/s), against no bias with the rule above.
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
    geom: LinkGeometry, xy: np.ndarray, vel: np.ndarray, cfg: ObserverConfig,
    tolerance_m: np.ndarray | None = None,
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
        Uses heading_tolerance_deg, min_speed_mps and, without ``tolerance_m``,
        lateral_tolerance_m.
    tolerance_m : ndarray, shape (L,), optional
        Lateral tolerance of every link (m; :meth:`ObserverConfig.tolerances`).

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
    if tolerance_m is None:
        tolerance_m = np.full(len(geom.link_ids), cfg.for_network(None).lateral_tolerance_m)
    tol_link = np.asarray(tolerance_m, float)
    pi, si = geom.tree.query(shapely.points(xy), predicate="dwithin",
                             distance=float(tol_link.max()))
    if len(pi) == 0:
        return Matches(link, s_out, v_out, near)
    tol = tol_link[geom.seg_link[si]]
    a = geom.seg_a[si]
    e = geom.seg_e[si]
    ln = geom.seg_len[si]
    d = xy[pi] - a
    u = np.einsum("ij,ij->i", d, e) / (ln * ln)
    outside = (geom.seg_first[si] & (u < 0)) | (geom.seg_last[si] & (u > 1))
    uc = np.clip(u, 0.0, 1.0)
    foot = a + uc[:, None] * e
    dist = np.hypot(*(xy[pi] - foot).T)
    near[pi[dist <= tol]] = True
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
    if cfg.max_speed_mps is not None:  # faster than any walker: a cyclist, not a pedestrian
        ok &= speed <= cfg.max_speed_mps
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
