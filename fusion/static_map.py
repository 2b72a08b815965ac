"""Static-map filter: an occupancy grid rasterised from building polygons (paper III-C).

A cell is occupied if its centre lies inside a building grown by ``dilation_m`` plus half a
cell diagonal, so every point within ``dilation_m`` of a building (in particular every exact
building return) falls in an occupied cell. Points are tested in the map frame obtained with
the *localized* pose, so localization error leaks building returns through the filter as on
the real vehicle.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import Polygon

from fusion.config import StaticMapConfig


@dataclass(frozen=True)
class OccupancyGrid:
    """A boolean grid in the map frame.

    Attributes
    ----------
    origin_xy : (2,) float array
        Map position of the lower-left corner of cell (0, 0) (m).
    resolution_m : float
        Cell size (m).
    occupied : (ny, nx) bool array
        ``occupied[j, i]`` covers x in [x0 + i res, x0 + (i+1) res), same for y with j.
    """

    origin_xy: np.ndarray
    resolution_m: float
    occupied: np.ndarray

    def is_occupied(self, xy: np.ndarray) -> np.ndarray:
        """Whether each point ``xy`` ((n, 2), m) lies in an occupied cell (outside: free)."""
        xy = np.asarray(xy, float).reshape(-1, 2)
        ij = np.floor((xy - self.origin_xy) / self.resolution_m).astype(np.int64)
        ny, nx = self.occupied.shape
        inside = (ij[:, 0] >= 0) & (ij[:, 0] < nx) & (ij[:, 1] >= 0) & (ij[:, 1] < ny)
        out = np.zeros(len(xy), bool)
        out[inside] = self.occupied[ij[inside, 1], ij[inside, 0]]
        return out


def rasterize(buildings: Sequence[Polygon], config: StaticMapConfig) -> OccupancyGrid:
    """Occupancy grid of dilated building footprints.

    Parameters
    ----------
    buildings : sequence of shapely.Polygon
        Building footprints (m).
    config : StaticMapConfig
        ``resolution_m`` and ``dilation_m``.

    Returns
    -------
    OccupancyGrid
        Covers the buildings' bounds plus the dilation; empty (1x1 free) with no buildings.
    """
    res = config.resolution_m
    # + 3%: the buffer's polygonal arcs (quad_segs=4) lie up to 2% inside the true offset.
    grow = (config.dilation_m + res * np.sqrt(0.5)) * 1.03
    polys = [b for b in buildings if not b.is_empty]
    if not polys:
        return OccupancyGrid(np.zeros(2), res, np.zeros((1, 1), bool))
    b = np.array([p.bounds for p in polys])
    x0 = np.floor((b[:, 0].min() - grow) / res) * res - res
    y0 = np.floor((b[:, 1].min() - grow) / res) * res - res
    nx = int(np.ceil((b[:, 2].max() + grow - x0) / res)) + 2
    ny = int(np.ceil((b[:, 3].max() + grow - y0) / res)) + 2
    occ = np.zeros((ny, nx), bool)
    for p in polys:
        g = p.buffer(grow, quad_segs=4)
        shapely.prepare(g)
        gx0, gy0, gx1, gy1 = g.bounds
        i0 = max(int(np.floor((gx0 - x0) / res)), 0)
        i1 = min(int(np.ceil((gx1 - x0) / res)), nx - 1)
        j0 = max(int(np.floor((gy0 - y0) / res)), 0)
        j1 = min(int(np.ceil((gy1 - y0) / res)), ny - 1)
        cx = x0 + (np.arange(i0, i1 + 1) + 0.5) * res
        cy = y0 + (np.arange(j0, j1 + 1) + 0.5) * res
        occ[j0:j1 + 1, i0:i1 + 1] |= contains_centres(g, cx, cy)
    return OccupancyGrid(np.array([x0, y0]), res, occ)


#: Tile sizes (cells) of :func:`contains_centres`: tiles are classified whole, mixed tiles are
#: split into the next size, the last level cell by cell.
_TILES = (64, 8)


def contains_centres(geom, cx: np.ndarray, cy: np.ndarray) -> np.ndarray:
    """``shapely.contains_xy(geom, *np.meshgrid(cx, cy))``, classifying whole tiles first.

    A tile of cell centres whose bounding box lies in the interior of ``geom``
    (``contains_properly``) is all inside; one whose box is ``disjoint`` from ``geom`` is all
    outside; only the tiles that straddle the boundary are tested point by point. GEOS decides
    all three predicates exactly on the same coordinates, so the result is the same.

    Parameters
    ----------
    geom : shapely geometry
        Prepared (``shapely.prepare``) for speed.
    cx, cy : (nx,), (ny,) float arrays
        Increasing cell-centre coordinates (m).

    Returns
    -------
    (ny, nx) bool array
    """
    ny, nx = len(cy), len(cx)
    out = np.zeros((ny, nx), bool)
    tiles = [(0, ny, 0, nx)]
    for size in _TILES:
        split = [(ja, min(ja + size, jb), ia, min(ia + size, ib))
                 for j0, jb, i0, ib in tiles
                 for ja in range(j0, jb, size) for ia in range(i0, ib, size)]
        whole = [t for t in split if t[1] - t[0] >= 2 and t[3] - t[2] >= 2]
        tiles = [t for t in split if not (t[1] - t[0] >= 2 and t[3] - t[2] >= 2)]
        if whole:
            w = np.array(whole)
            boxes = shapely.box(cx[w[:, 2]], cy[w[:, 0]], cx[w[:, 3] - 1], cy[w[:, 1] - 1])
            inside = shapely.contains_properly(geom, boxes)
            outside = shapely.disjoint(geom, boxes)
            for (ja, jb, ia, ib), yes in zip(whole, inside, strict=True):
                if yes:
                    out[ja:jb, ia:ib] = True
            tiles += [t for t, yes, no in zip(whole, inside, outside, strict=True)
                      if not (yes or no)]
    for ja, jb, ia, ib in tiles:
        gx, gy = np.meshgrid(cx[ia:ib], cy[ja:jb])
        out[ja:jb, ia:ib] = shapely.contains_xy(geom, gx, gy)
    return out
