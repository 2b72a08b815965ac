"""Link geometry arrays and the sensing region's observed stretches.

The sensing region is a sector of radius R and field of view F at the sensor pose. Its
intersection with a link is computed per polyline segment in closed form (a quadratic for
the disk, a linear inequality per half-plane), vectorised over (pose, segment) pairs, and
merged into pieces ``[x2, x1]`` of arclength along the link. With
``visibility_halfwidth_m = w > 0`` a stretch counts only where the centre line *and* the two
parallel lines at lateral offsets -w and +w are inside the region, so walkers on either
sidewalk there are certainly inside it (the sector is convex for F <= 180 deg).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import LineString
from shapely.ops import substring

from observer._kernels import merge_runs
from observer.config import ObserverConfig
from sumo_net.network import PedestrianNetwork


@dataclass(frozen=True)
class LinkGeometry:
    """All links' polyline segments as flat arrays (network link order).

    Attributes
    ----------
    link_ids : tuple of str
        Link ids, index = link index.
    lengths_m : ndarray, shape (L,)
    seg_link : ndarray of int, shape (S,)
        Link index of each segment.
    seg_a : ndarray, shape (S, 2)
        Segment start (m).
    seg_e : ndarray, shape (S, 2)
        Segment vector end - start (m).
    seg_len : ndarray, shape (S,)
        Segment length (m).
    seg_s0 : ndarray, shape (S,)
        Arclength of the segment start along its link (m).
    seg_first, seg_last : ndarray of bool, shape (S,)
        Whether the segment is its link's first / last one.
    tree : shapely.STRtree
        Spatial index over the segments (same order).
    buildings : tuple of shapely.Polygon
    """

    link_ids: tuple[str, ...]
    lengths_m: np.ndarray
    seg_link: np.ndarray
    seg_a: np.ndarray
    seg_e: np.ndarray
    seg_len: np.ndarray
    seg_s0: np.ndarray
    seg_first: np.ndarray
    seg_last: np.ndarray
    tree: shapely.STRtree
    buildings: tuple

    @property
    def seg_dir(self) -> np.ndarray:
        """Unit direction of each segment, shape (S, 2)."""
        return self.seg_e / self.seg_len[:, None]

    @property
    def seg_normal(self) -> np.ndarray:
        """Unit left normal of each segment, shape (S, 2)."""
        d = self.seg_dir
        return np.column_stack([-d[:, 1], d[:, 0]])


def link_geometry(network: PedestrianNetwork) -> LinkGeometry:
    """Precompute the segment arrays of every link of ``network`` (once per network)."""
    a_list, e_list, link_idx, s0_list, first, last = [], [], [], [], [], []
    for li, lk in enumerate(network.links.values()):
        pts = np.asarray(lk.geometry.coords, dtype=float)[:, :2]
        e = np.diff(pts, axis=0)
        ln = np.hypot(e[:, 0], e[:, 1])
        keep = ln > 1e-9
        a, e, ln = pts[:-1][keep], e[keep], ln[keep]
        s0 = np.concatenate([[0.0], np.cumsum(ln)[:-1]])
        # rescale so that the segments' arclength ends exactly at the link's length
        scale = lk.length_m / ln.sum() if ln.sum() > 0 else 1.0
        a_list.append(a)
        e_list.append(e)
        s0_list.append(s0 * scale)
        link_idx.append(np.full(len(a), li))
        f = np.zeros(len(a), bool)
        la = np.zeros(len(a), bool)
        if len(a):
            f[0] = True
            la[-1] = True
        first.append(f)
        last.append(la)
    seg_a = np.concatenate(a_list)
    seg_e = np.concatenate(e_list)
    seg_len = np.hypot(seg_e[:, 0], seg_e[:, 1])
    lines = shapely.linestrings(np.stack([seg_a, seg_a + seg_e], axis=1))
    return LinkGeometry(
        link_ids=tuple(network.links), lengths_m=network.lengths_m,
        seg_link=np.concatenate(link_idx), seg_a=seg_a, seg_e=seg_e, seg_len=seg_len,
        seg_s0=np.concatenate(s0_list), seg_first=np.concatenate(first),
        seg_last=np.concatenate(last), tree=shapely.STRtree(lines),
        buildings=tuple(network.buildings),
    )


def sensor_poses(xy: np.ndarray, yaw: np.ndarray, cfg: ObserverConfig) -> np.ndarray:
    """Sensor origin from vehicle poses and the mounting offset.

    Parameters
    ----------
    xy : ndarray, shape (K, 2)
        Vehicle positions (m).
    yaw : ndarray, shape (K,)
        Headings (rad, CCW from +x).

    Returns
    -------
    ndarray, shape (K, 2)
        Sensor positions (m).
    """
    fwd, left = cfg.mount_offset_m
    c, s = np.cos(yaw), np.sin(yaw)
    return xy + np.column_stack([fwd * c - left * s, fwd * s + left * c])


def _disk_interval(a: np.ndarray, e: np.ndarray, r: float) -> tuple[np.ndarray, np.ndarray]:
    """u-interval of a + u e inside the disk |p| <= r (empty -> lo > hi)."""
    qa = np.einsum("ij,ij->i", e, e)
    qb = 2.0 * np.einsum("ij,ij->i", a, e)
    qc = np.einsum("ij,ij->i", a, a) - r * r
    disc = qb * qb - 4.0 * qa * qc
    sq = np.sqrt(np.maximum(disc, 0.0))
    lo = np.where(disc >= 0, (-qb - sq) / (2 * qa), np.inf)
    hi = np.where(disc >= 0, (-qb + sq) / (2 * qa), -np.inf)
    return lo, hi


def _halfplane_interval(
    a: np.ndarray, e: np.ndarray, k: np.ndarray
) -> tuple[np.ndarray, np.ndarray]:
    """u-interval where k . (a + u e) >= 0; k has shape (P, 2)."""
    alpha = np.einsum("ij,ij->i", k, a)
    beta = np.einsum("ij,ij->i", k, e)
    with np.errstate(divide="ignore", invalid="ignore"):
        root = -alpha / beta
    lo = np.where(beta > 0, root, np.where(beta < 0, -np.inf, np.where(alpha >= 0, -np.inf,
                                                                          np.inf)))
    hi = np.where(beta < 0, root, np.where(beta > 0, np.inf, np.where(alpha >= 0, np.inf,
                                                                         -np.inf)))
    return lo, hi


@dataclass(frozen=True)
class Pieces:
    """Observed stretches: one row per (pose, link, piece).

    Attributes
    ----------
    pose : ndarray of int, shape (Q,)
        Index into the poses passed to :func:`observed_pieces`.
    link : ndarray of int, shape (Q,)
        Link index.
    x2_m, x1_m : ndarray, shape (Q,)
        Arclength bounds of the stretch along the link, x2 < x1 (m).
    """

    pose: np.ndarray
    link: np.ndarray
    x2_m: np.ndarray
    x1_m: np.ndarray


def observed_pieces(
    geom: LinkGeometry, sensor_xy: np.ndarray, heading: np.ndarray, cfg: ObserverConfig,
    min_piece_m: float = 1e-3, band_m: np.ndarray | None = None,
) -> Pieces:
    """Intersect the sensing sector at every pose with every link.

    Parameters
    ----------
    geom : LinkGeometry
    sensor_xy : ndarray, shape (K, 2)
        Sensor positions (m).
    heading : ndarray, shape (K,)
        Sensor headings (rad, CCW from +x).
    cfg : ObserverConfig
        Uses range_m, fov_deg, occlusion and, without ``band_m``, visibility_halfwidth_m.
    min_piece_m : float
        Shorter pieces are dropped (m).
    band_m : ndarray, shape (L,), optional
        Band of every link (m): a stretch counts where its centre line and both lines at
        this lateral offset are inside the sector (:meth:`ObserverConfig.bands`). Default:
        ``cfg.visibility_halfwidth_m`` (3 m when None) for every link.

    Returns
    -------
    Pieces
        Sorted by (pose, link, x2).
    """
    r = cfg.range_m
    if band_m is None:
        band_m = np.full(len(geom.link_ids), cfg.for_network(None).visibility_halfwidth_m)
    band_m = np.asarray(band_m, float)
    w_max = float(band_m.max(initial=0.0))
    sensor_xy = np.asarray(sensor_xy, float).reshape(-1, 2)
    heading = np.asarray(heading, float).reshape(-1)
    empty = Pieces(np.zeros(0, int), np.zeros(0, int), np.zeros(0), np.zeros(0))
    if len(sensor_xy) == 0:
        return empty
    pts = shapely.points(sensor_xy)
    pi, si = geom.tree.query(pts, predicate="dwithin", distance=r + w_max)
    if len(pi) == 0:
        return empty
    o = sensor_xy[pi]
    e = geom.seg_e[si]
    normal = geom.seg_normal[si]
    half = np.radians(cfg.fov_deg) / 2.0
    psi = heading[pi]
    # inward normals of the two boundary rays at psi +/- half
    k_left = np.column_stack([np.sin(psi + half), -np.cos(psi + half)])
    k_right = np.column_stack([-np.sin(psi - half), np.cos(psi - half)])
    w_seg = band_m[geom.seg_link[si]]
    # one copy when every band is 0 (the centre line only), else the lines at -w, 0, +w
    offsets = (0.0,) if w_max == 0 else (-1.0, 0.0, 1.0)
    copies = []  # per copy: list of (lo, hi) branches whose union is the visible set
    for off in offsets:
        a = geom.seg_a[si] + (off * w_seg)[:, None] * normal - o
        dlo, dhi = _disk_interval(a, e, r)
        if cfg.fov_deg >= 360.0:
            copies.append([(dlo, dhi)])
            continue
        llo, lhi = _halfplane_interval(a, e, k_left)
        rlo, rhi = _halfplane_interval(a, e, k_right)
        if cfg.fov_deg <= 180.0:  # convex wedge: intersection of the half-planes
            copies.append([(np.maximum.reduce([dlo, llo, rlo]),
                            np.minimum.reduce([dhi, lhi, rhi]))])
        else:  # reflex wedge: union of the half-planes
            copies.append([(np.maximum(dlo, llo), np.minimum(dhi, lhi)),
                           (np.maximum(dlo, rlo), np.minimum(dhi, rhi))])
    los, his = [], []
    for combo in np.ndindex(*[len(c) for c in copies]):
        lo = np.zeros(len(pi))
        hi = np.ones(len(pi))
        for c, b in zip(copies, combo, strict=True):
            lo = np.maximum(lo, c[b][0])
            hi = np.minimum(hi, c[b][1])
        los.append(lo)
        his.append(hi)
    lo = np.concatenate(los)
    hi = np.concatenate(his)
    pair = np.tile(np.arange(len(pi)), len(los))
    ok = hi > lo
    lo, hi, pair = lo[ok], hi[ok], pair[ok]
    seg = si[pair]
    s_lo = geom.seg_s0[seg] + lo * geom.seg_len[seg]
    s_hi = geom.seg_s0[seg] + hi * geom.seg_len[seg]
    pose = pi[pair]
    link = geom.seg_link[seg]
    if cfg.occlusion and geom.buildings:
        pose, link, s_lo, s_hi = _subtract_occlusion(geom, sensor_xy, pose, link, s_lo, s_hi,
                                                     cfg)
    return _merge(pose, link, s_lo, s_hi, geom.lengths_m, min_piece_m, cfg.offset_merge)


def _merge(pose, link, s_lo, s_hi, lengths, min_piece_m, offset: bool = False) -> Pieces:
    """Union of intervals per (pose, link) (:func:`observer._kernels.merge_runs`).

    ``offset``: the old arithmetic, which shifted every (pose, link) group by a multiple of
    twice the longest link and shifted it back, rounding a piece's end by up to
    ulp(groups x length) (~1e-10 m); kept to reproduce old outputs byte for byte.
    """
    if len(pose) == 0:
        return Pieces(np.zeros(0, int), np.zeros(0, int), np.zeros(0), np.zeros(0))
    order = np.lexsort((s_lo, link, pose))
    pose, link, s_lo, s_hi = pose[order], link[order], s_lo[order], s_hi[order]
    grp_change = np.concatenate([[True], (pose[1:] != pose[:-1]) | (link[1:] != link[:-1])])
    gid = np.cumsum(grp_change) - 1
    if offset:
        big = 2.0 * (float(np.max(lengths)) + 1.0)
        lo_g = s_lo + gid * big
        hi_g = s_hi + gid * big
        run_hi = np.maximum.accumulate(hi_g)
        new = np.concatenate([[True], lo_g[1:] > run_hi[:-1] + 1e-9])
        new |= grp_change
        starts = np.flatnonzero(new)
        x2 = s_lo[starts]
        x1 = np.maximum.reduceat(hi_g, starts) - gid[starts] * big
    else:
        starts, x2, x1 = merge_runs(gid, s_lo, s_hi, 1e-9)
    keep = (x1 - x2) >= min_piece_m
    return Pieces(pose[starts][keep], link[starts][keep], x2[keep], x1[keep])


def _subtract_occlusion(geom, sensor_xy, pose, link, s_lo, s_hi, cfg):
    """Remove the arclength where the centre line is hidden by a building (shapely).

    The shadow of a building seen from the sensor is the union of the building and, for
    each of its edges, the quadrilateral between the edge and the edge pushed radially out
    to twice the range. Intervals are clipped on the link's centre line only.
    """
    bld = np.array(geom.buildings, dtype=object)
    btree = shapely.STRtree(bld)
    r = cfg.range_m
    uniq = np.unique(pose)
    pq, bq = btree.query(shapely.points(sensor_xy[uniq]), predicate="dwithin", distance=r)
    if len(pq) == 0:
        return pose, link, s_lo, s_hi
    shadows: dict[int, object] = {}
    for k in np.unique(pq):
        o = sensor_xy[uniq[k]]
        parts = []
        for b in bld[bq[pq == k]]:
            ring = np.asarray(b.exterior.coords)[:, :2]
            p0, p1 = ring[:-1], ring[1:]
            far = 3.0 * r
            d0 = p0 - o
            d1 = p1 - o
            q0 = o + d0 / np.maximum(np.hypot(*d0.T), 1e-9)[:, None] * far
            q1 = o + d1 / np.maximum(np.hypot(*d1.T), 1e-9)[:, None] * far
            quads = shapely.polygons(np.stack([p0, p1, q1, q0, p0], axis=1))
            parts.append(shapely.union_all(shapely.make_valid(quads)))
            parts.append(b)
        shadows[int(uniq[k])] = shapely.union_all(parts)
    out = ([], [], [], [])
    lines = {}
    for li in np.unique(link):
        lines[int(li)] = _link_line(geom, int(li))
    for i in range(len(pose)):
        sh = shadows.get(int(pose[i]))
        if sh is None:
            for col, v in zip(out, (pose[i], link[i], s_lo[i], s_hi[i]), strict=True):
                col.append(v)
            continue
        line = lines[int(link[i])]
        sub = substring(line, s_lo[i], s_hi[i])
        vis = sub.difference(sh)
        for g in getattr(vis, "geoms", [vis]):
            if g.is_empty or g.length <= 0:
                continue
            c = np.asarray(g.coords)
            a = line.project(shapely.Point(c[0]))
            b = line.project(shapely.Point(c[-1]))
            for col, v in zip(out, (pose[i], link[i], min(a, b), max(a, b)), strict=True):
                col.append(v)
    return (np.asarray(out[0], int), np.asarray(out[1], int), np.asarray(out[2], float),
            np.asarray(out[3], float))


def _link_line(geom: LinkGeometry, li: int) -> LineString:
    m = geom.seg_link == li
    a = geom.seg_a[m]
    pts = np.vstack([a, a[-1:] + geom.seg_e[m][-1:]])
    return LineString(pts)


def points_in_sector(vehicle_pose: np.ndarray, xy: np.ndarray, cfg: ObserverConfig) -> np.ndarray:
    """Mask of points inside the sensing sector (range ``range_m``, field of view ``fov_deg``
    centred on the heading, sensor at ``mount_offset_m``).

    Parameters
    ----------
    vehicle_pose : ndarray, shape (3,) or (n, 3)
        x, y (m), yaw (rad) of the vehicle reference point: one pose for all points, or one
        per point.
    xy : ndarray, shape (n, 2)
        Points (m).
    cfg : ObserverConfig

    Returns
    -------
    ndarray of bool, shape (n,)
    """
    pose = np.asarray(vehicle_pose, dtype=float).reshape(-1, 3)
    sensor = sensor_poses(pose[:, :2], pose[:, 2], cfg)
    d = np.asarray(xy, dtype=float).reshape(-1, 2) - sensor
    r2 = d[:, 0] * d[:, 0] + d[:, 1] * d[:, 1]
    half = np.radians(cfg.fov_deg) / 2.0
    if half >= np.pi:
        ang_ok = np.ones(len(d), dtype=bool)
    else:  # angle to the heading <= F/2, via the dot product
        ang_ok = d[:, 0] * np.cos(pose[:, 2]) + d[:, 1] * np.sin(pose[:, 2]) >= (
            np.cos(half) * np.sqrt(r2))
    return (r2 <= cfg.range_m**2) & ang_ok
