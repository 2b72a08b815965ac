"""The static world the sensors see: mapped buildings and unmapped clutter.

Buildings are polygons (``PedestrianNetwork.buildings``); the ray caster sees their rings as
one-sided segments. Clutter (trees, poles, benches, parked bicycles) is static but absent from
the static map, so its LIDAR returns survive the static filter and become clusters: the false
tracks the camera fusion must reject. :func:`place_clutter` scatters it beside the walking
paths of a network (or uniformly in bounds), outside buildings, seeded by the caller's rng.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import LineString, Polygon
from shapely.geometry.polygon import orient

from fusion.errors import FusionConfigError

#: Clutter kinds and their shape: circles (cx, cy, r) or segments (ax, ay, bx, by).
CIRCLE_KINDS = ("tree", "pole")
SEGMENT_KINDS = ("bench", "bicycle")

# Clutter sizes in the LIDAR's beam plane (our choice, typical street furniture): tree trunks
# of a radius uniform in TREE_RADIUS_M, poles of POLE_RADIUS_M, benches and parked bicycles as
# segments of BENCH_LENGTH_M and BICYCLE_LENGTH_M; benches stand along the path, bicycles at up
# to BICYCLE_SKEW_RAD from it.
TREE_RADIUS_M = (0.12, 0.3)
POLE_RADIUS_M = 0.06
BENCH_LENGTH_M = 1.6
BICYCLE_LENGTH_M = 1.75
BICYCLE_SKEW_RAD = 0.3
#: The path direction at an object is taken over this distance either side of it (m).
_TANGENT_HALF_BASE_M = 0.5


@dataclass(frozen=True)
class Clutter:
    """Unmapped static objects.

    Attributes
    ----------
    circles : (c, 3) float array
        ``cx, cy, r`` (m): trees and poles.
    circle_kind : (c,) str array
        ``"tree"`` or ``"pole"``.
    segments : (s, 4) float array
        ``ax, ay, bx, by`` (m): benches and parked bicycles, seen from both sides.
    segment_kind : (s,) str array
        ``"bench"`` or ``"bicycle"``.
    lookalike : (c,) bool array
        Circles a pedestrian detector may mistake for a person (trees and poles, by default
        all of them; a camera fires on them with ``CameraConfig.lookalike_prob``).
    """

    circles: np.ndarray = field(default_factory=lambda: np.zeros((0, 3)))
    circle_kind: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype="<U8"))
    segments: np.ndarray = field(default_factory=lambda: np.zeros((0, 4)))
    segment_kind: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype="<U8"))
    lookalike: np.ndarray = field(default_factory=lambda: np.zeros(0, dtype=bool))

    @staticmethod
    def empty() -> Clutter:
        """No clutter."""
        return Clutter()

    def __len__(self) -> int:
        return len(self.circles) + len(self.segments)


def building_segments(buildings: Sequence[Polygon]) -> np.ndarray:
    """Edges of building polygons, oriented with the solid on their left.

    Parameters
    ----------
    buildings : sequence of shapely.Polygon (or MultiPolygon)
        Building footprints (m).

    Returns
    -------
    (s, 4) float array
        ``ax, ay, bx, by`` per edge (m); exteriors counter-clockwise, holes clockwise, so every
        edge faces empty space on its right (the ray caster culls back faces with this).
    """
    out = []
    for b in buildings:
        geoms = getattr(b, "geoms", [b])
        for p in geoms:
            if p.is_empty:
                continue
            p = orient(p, 1.0)
            for ring in (p.exterior, *p.interiors):
                c = np.asarray(ring.coords, float)[:, :2]
                if len(c) >= 2:
                    out.append(np.hstack([c[:-1], c[1:]]))
    if not out:
        return np.zeros((0, 4))
    seg = np.vstack(out)
    keep = np.hypot(seg[:, 2] - seg[:, 0], seg[:, 3] - seg[:, 1]) > 1e-9
    return seg[keep]


@dataclass(frozen=True)
class StaticWorld:
    """Everything static the LIDAR and cameras see, as primitive arrays.

    Attributes
    ----------
    segments : (s, 4) float array
        Building edges first, then clutter segments (m).
    one_sided : (s,) bool array
        True for building edges (back faces culled).
    circles : (c, 3) float array
        Clutter circles (m).
    n_building_segments : int
        Number of leading building edges in ``segments``.
    lookalike : (c,) bool array
        Clutter circles that can trigger false camera boxes.
    circle_id : (c,) int array, optional
        Index of each circle in the whole world (:meth:`near` keeps them): a stable identity
        for objects whose detector response has memory. Default ``0..c-1``.
    """

    segments: np.ndarray
    one_sided: np.ndarray
    circles: np.ndarray
    n_building_segments: int
    lookalike: np.ndarray
    circle_id: np.ndarray | None = None

    def __post_init__(self) -> None:
        if self.circle_id is None:
            object.__setattr__(self, "circle_id", np.arange(len(self.circles), dtype=np.int64))

    @staticmethod
    def build(buildings: Sequence[Polygon], clutter: Clutter | None = None) -> StaticWorld:
        """Primitive arrays from building polygons and clutter."""
        clutter = clutter if clutter is not None else Clutter.empty()
        bseg = building_segments(buildings)
        cseg = np.asarray(clutter.segments, float).reshape(-1, 4)
        seg = np.vstack([bseg, cseg])
        one = np.r_[np.ones(len(bseg), bool), np.zeros(len(cseg), bool)]
        cir = np.asarray(clutter.circles, float).reshape(-1, 3)
        look = np.asarray(clutter.lookalike, bool).reshape(-1)
        if len(look) != len(cir):
            look = np.ones(len(cir), bool)
        return StaticWorld(seg, one, cir, len(bseg), look)

    def near(self, xy: np.ndarray, radius_m: float, compiled: bool = False) -> StaticWorld:
        """The primitives within ``radius_m`` of any of the points ``xy`` ((n, 2), m).

        Kept: those within ``radius_m`` plus the points' largest distance from their mean, of
        that mean. ``compiled``: the distances in one compiled loop
        (:func:`fusion.kernels.world.near_masks`), same selection.
        """
        xy = np.asarray(xy, float).reshape(-1, 2)
        # xy.mean(axis=0) without its Python wrapper: the same sum and the same division
        c = np.add.reduce(xy, axis=0) / len(xy) if len(xy) else xy.mean(axis=0)
        if compiled and len(xy):
            from fusion.kernels.world import near_masks

            ks, kc = near_masks(np.ascontiguousarray(xy), np.ascontiguousarray(c),
                                float(radius_m), self.segments, self.circles)
            nb = int(ks[: self.n_building_segments].sum())
            return StaticWorld(self.segments[ks], self.one_sided[ks], self.circles[kc], nb,
                               self.lookalike[kc], self.circle_id[kc])
        rad = radius_m + float(np.max(np.hypot(*(xy - c).T))) if len(xy) else radius_m
        seg = self.segments
        if len(seg):
            d = _point_segment_distance(c, seg)
            ks = d <= rad
        else:
            ks = np.zeros(0, bool)
        kc = np.hypot(*(self.circles[:, :2] - c).T) - self.circles[:, 2] <= rad
        nb = int(ks[: self.n_building_segments].sum())
        return StaticWorld(seg[ks], self.one_sided[ks], self.circles[kc], nb, self.lookalike[kc],
                           self.circle_id[kc])


def _point_segment_distance(p: np.ndarray, seg: np.ndarray) -> np.ndarray:
    ax, ay, bx, by = seg.T
    ex, ey = bx - ax, by - ay
    el2 = np.maximum(ex * ex + ey * ey, 1e-18)
    u = np.clip(((p[0] - ax) * ex + (p[1] - ay) * ey) / el2, 0, 1)
    return np.hypot(p[0] - ax - u * ex, p[1] - ay - u * ey)


def _paths_of(network_or_paths) -> list[LineString]:
    links = getattr(network_or_paths, "links", None)
    if isinstance(links, dict):
        seen, out = set(), []
        for lk in links.values():
            key = getattr(lk, "path_id", lk.id)
            if key not in seen:
                seen.add(key)
                out.append(lk.geometry)
        return out
    return [g if isinstance(g, LineString) else LineString(g) for g in network_or_paths]


def place_clutter(
    network_or_paths,
    buildings: Sequence[Polygon],
    rng: np.random.Generator,
    density_per_100m: float = 4.0,
    offset_m: tuple[float, float] = (1.8, 4.0),
    kinds_prob: tuple[float, float, float, float] = (0.5, 0.15, 0.2, 0.15),
    clearance_m: float = 0.5,
) -> Clutter:
    """Scatter trees, poles, benches and bicycles beside walking paths.

    Parameters
    ----------
    network_or_paths : PedestrianNetwork, sequence of LineString / (k, 2) arrays, or bounds
        Where people walk: a network (its links' geometries, one per path), polylines, or a
        4-tuple ``(xmin, ymin, xmax, ymax)`` for uniform placement in a box.
    buildings : sequence of shapely.Polygon
        Objects are not placed inside or within ``clearance_m`` of a building.
    rng : numpy.random.Generator
        Source of randomness.
    density_per_100m : float
        Mean objects per 100 m of path (per 100 m x 100 m for bounds).
    offset_m : (float, float)
        Range of lateral distance from the path centre line (m), either side.
    kinds_prob : 4 floats
        Probabilities of tree, pole, bench, bicycle.
    clearance_m : float
        Minimum distance to buildings (m).

    Returns
    -------
    Clutter
    """
    if density_per_100m < 0:
        raise FusionConfigError(f"clutter: density_per_100m must be >= 0, got {density_per_100m}",
                                field="density_per_100m")
    p = np.asarray(kinds_prob, float)
    if p.shape != (4,) or (p < 0).any() or p.sum() <= 0:
        raise FusionConfigError("clutter: kinds_prob must be 4 non-negative numbers (tree, pole, "
                                "bench, bicycle)", field="kinds_prob")
    p = p / p.sum()
    if (isinstance(network_or_paths, tuple) and len(network_or_paths) == 4
            and all(np.isscalar(v) for v in network_or_paths)):
        x0, y0, x1, y1 = map(float, network_or_paths)
        n = rng.poisson(density_per_100m * (x1 - x0) * (y1 - y0) / 1e4)
        xy = np.c_[rng.uniform(x0, x1, n), rng.uniform(y0, y1, n)]
        heading = rng.uniform(-np.pi, np.pi, n)
    else:
        pts, hds = [], []
        for line in _paths_of(network_or_paths):
            n = rng.poisson(density_per_100m * line.length / 100.0)
            if n == 0 or line.length == 0:
                continue
            s = rng.uniform(0, line.length, n)
            a = shapely.line_interpolate_point(line, s)
            b = shapely.line_interpolate_point(line, np.minimum(s + _TANGENT_HALF_BASE_M,
                                                                line.length))
            a0 = shapely.line_interpolate_point(line, np.maximum(s - _TANGENT_HALF_BASE_M, 0.0))
            pa = shapely.get_coordinates(a)
            tb = shapely.get_coordinates(b) - shapely.get_coordinates(a0)
            tb /= np.maximum(np.hypot(*tb.T), 1e-9)[:, None]
            side = rng.choice([-1.0, 1.0], n)
            off = rng.uniform(offset_m[0], offset_m[1], n) * side
            nrm = np.c_[-tb[:, 1], tb[:, 0]]
            pts.append(pa + off[:, None] * nrm)
            hds.append(np.arctan2(tb[:, 1], tb[:, 0]))
        xy = np.vstack(pts) if pts else np.zeros((0, 2))
        heading = np.concatenate(hds) if hds else np.zeros(0)
    n = len(xy)
    kind = rng.choice(4, size=n, p=p)
    radius = np.where(kind == 0, rng.uniform(*TREE_RADIUS_M, n), POLE_RADIUS_M)
    length = np.where(kind == 2, BENCH_LENGTH_M, BICYCLE_LENGTH_M)
    heading = heading + np.where(kind == 3, rng.uniform(-BICYCLE_SKEW_RAD, BICYCLE_SKEW_RAD, n),
                                 0.0)
    if buildings and n:
        union = shapely.union_all([b.buffer(clearance_m) for b in buildings])
        bad = shapely.intersects_xy(union, xy[:, 0], xy[:, 1])
    else:
        bad = np.zeros(n, bool)
    is_c = (kind <= 1) & ~bad
    is_s = (kind >= 2) & ~bad
    circles = np.c_[xy[is_c], radius[is_c]]
    half = 0.5 * length[is_s]
    u = np.c_[np.cos(heading[is_s]), np.sin(heading[is_s])]
    segs = np.hstack([xy[is_s] - half[:, None] * u, xy[is_s] + half[:, None] * u])
    names = np.array(["tree", "pole", "bench", "bicycle"])
    return Clutter(
        circles=circles.reshape(-1, 3),
        circle_kind=names[kind[is_c]],
        segments=segs.reshape(-1, 4),
        segment_kind=names[kind[is_s]],
        lookalike=np.ones(int(is_c.sum()), bool),
    )
