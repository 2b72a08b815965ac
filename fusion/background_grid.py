"""The static-map filter without a map: a background occupancy grid learned from the scans.

A recorded log usually comes without the building map the simulated shuttle has. What does
not move is then learned from the scans themselves: per grid cell, how often a beam that
reached the cell ended in it. This is the counting ("frequentist") occupancy grid of
Moravec and Elfes (1985, "High resolution maps from wide angle sonar", ICRA) in the form of
Thrun, Burgard and Fox (2005, *Probabilistic Robotics*, section 9.2): a cell is visited by a
scan when the beam through it reaches it (its range is at least the cell's), hit when the
beam's return falls in it; ``hits / visits`` estimates how often the cell is occupied. Walls,
furniture and parked objects are occupied in most of the scans that see them; a person
walking by occupies a cell for a few scans of hundreds. Cells occupied in at least
``occupied_fraction`` of their visits (and hit at least ``min_hits`` times) are background,
grown by ``dilation_cells``; the result is an :class:`fusion.static_map.OccupancyGrid`, the
same filter the pipeline applies to emulated scans with a map.

The grid is learned in the frame the points are given in: the map frame when the log has
sensor poses, the sensor's own frame otherwise (a stationary sensor). For a sensor that moves
slowly without poses, ``window_s`` learns one grid per stretch of the log from the scans
within ``window_s / 2`` of it, so that the background follows the sensor (a person who stands
still for longer than about ``occupied_fraction * window_s`` becomes background too).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from campus_core.fields import POSITIVE, PROBABILITY, Interval, check_fields, param
from fusion.errors import FusionConfigError
from fusion.static_map import OccupancyGrid


def _error(message: str) -> FusionConfigError:
    return FusionConfigError(message, field=message.split(": ", 1)[0])


@dataclass(frozen=True)
class BackgroundConfig:
    """Background occupancy grid learned from the scans (see the module docstring)."""

    resolution_m: float = param(0.1, unit="m", range=POSITIVE,
                                source="assumption: our choice, about a leg's width",
                                doc="Cell size.")
    """Cell size (m)."""
    occupied_fraction: float = param(0.5, unit="", range=PROBABILITY,
                                     source="measured: tuned on leg_tracker positive_1..4 and "
                                            "the first half of negative_2 "
                                            "(benchmarks/leg_tracker_scores.py)",
                                     doc="A cell hit in at least this share of the scans that "
                                         "reach it is background.")
    """A cell hit in at least this share of the scans that reach it is background."""
    min_hits: int = param(3, unit="", range=Interval(1, None),
                          source="assumption: our choice, a few scans",
                          doc="A background cell was hit at least this often.")
    """A background cell was hit at least this often."""
    hit_radius_cells: int = param(0, unit="cells", range=Interval(0, None),
                                  source="measured: tuned on leg_tracker positive_1..4 and "
                                         "the first half of negative_2",
                                  doc="A scan hits a cell when one of its returns falls "
                                      "this many cells from it or closer.")
    """A scan hits a cell when one of its returns falls within this many cells of it (0: in
    it), counted once per scan: a wall that runs along a cell boundary, its returns falling
    on either side by turns, is then hit in every scan."""
    dilation_cells: int = param(1, unit="cells", range=Interval(0, None),
                                source="assumption: our choice, covers range noise",
                                doc="Background cells grown by this many cells.")
    """Background cells grown by this many cells (range noise, a cell boundary)."""
    window_s: float = param(math.inf, unit="s", range=POSITIVE, finite=False,
                            source="setting: inf for a stationary sensor or one with poses",
                            doc="Learn one grid per stretch from the scans this close in "
                                "time (inf: one grid from the whole log).")
    """Learn one grid per stretch of the log from the scans within ``window_s / 2`` (s);
    ``inf``: one grid from the whole log (a stationary sensor, or poses given)."""
    stretch_s: float = param(1.0, unit="s", range=POSITIVE,
                             source="setting: how often a windowed grid is relearned",
                             doc="Length of the stretches that share one windowed grid.")
    """Length of the stretches of the log that share one windowed grid (s)."""
    max_range_m: float = param(30.0, unit="m", range=POSITIVE,
                               source="setting: the clustering range "
                                      "(dynamic_means.max_range_m)",
                               doc="Cells farther than this from the sensor are not learned.")
    """Cells farther than this from the sensor are not learned (m)."""

    def __post_init__(self) -> None:
        check_fields(self, "background", _error)
        if self.occupied_fraction <= 0:
            raise _error("background.occupied_fraction: expected a share > 0, got 0")


def _grid_box(origins: np.ndarray, reach: float, res: float) -> tuple[np.ndarray, int, int]:
    lo = np.floor((origins.min(0) - reach) / res) * res
    hi = np.ceil((origins.max(0) + reach) / res) * res
    n = np.round((hi - lo) / res).astype(int) + 1
    return lo, int(n[0]), int(n[1])


def learn_background(
    range_m: np.ndarray,
    angles_rad: np.ndarray,
    sensor_pose: np.ndarray,
    config: BackgroundConfig,
) -> OccupancyGrid:
    """The background grid of a set of scans.

    Parameters
    ----------
    range_m : (f, b) float array
        Ranges, ``inf`` for no valid return (m).
    angles_rad : (f, b) float array
        Beam angles in the sensor frame (rad), increasing along each scan.
    sensor_pose : (f, 3) float array
        Sensor pose per scan in the grid's frame (zeros: the sensor frame).
    config : BackgroundConfig

    Returns
    -------
    OccupancyGrid
        Background cells (occupied), in the frame of ``sensor_pose``.
    """
    res = config.resolution_m
    rng = np.asarray(range_m, float)
    ang = np.asarray(angles_rad, float)
    pose = np.asarray(sensor_pose, float).reshape(-1, 3)
    reach = config.max_range_m
    if len(rng) == 0:
        return OccupancyGrid(np.zeros(2), res, np.zeros((1, 1), bool))
    finite = rng[np.isfinite(rng)]
    reach = min(reach, float(finite.max()) + res) if len(finite) else res
    lo, nx, ny = _grid_box(pose[:, :2], reach, res)
    hits = np.zeros(nx * ny, np.int64)
    visits = np.zeros(nx * ny, np.int64)
    cx = lo[0] + (np.arange(nx) + 0.5) * res
    cy = lo[1] + (np.arange(ny) + 0.5) * res
    gx, gy = np.meshgrid(cx, cy)
    cells = np.c_[gx.ravel(), gy.ravel()]
    # hits: the cell of every valid return
    f, b = np.nonzero(np.isfinite(rng) & (rng <= reach))
    a = pose[f, 2] + ang[f, b]
    px = pose[f, 0] + rng[f, b] * np.cos(a)
    py = pose[f, 1] + rng[f, b] * np.sin(a)
    ix = np.floor((px - lo[0]) / res).astype(np.int64)
    iy = np.floor((py - lo[1]) / res).astype(np.int64)
    ok = (ix >= 0) & (ix < nx) & (iy >= 0) & (iy < ny)
    rad = config.hit_radius_cells
    if rad == 0:
        # once per scan: several returns of one scan in a cell (near the sensor) are one hit
        key = np.unique(f[ok] * (nx * ny) + iy[ok] * nx + ix[ok])
        np.add.at(hits, key % (nx * ny), 1)
    else:
        # every cell within rad of a return, once per scan
        off = np.arange(-rad, rad + 1)
        ox, oy = (a.ravel() for a in np.meshgrid(off, off))
        jx = (ix[ok][:, None] + ox).ravel()
        jy = (iy[ok][:, None] + oy).ravel()
        jf = np.repeat(f[ok], len(ox))
        inb = (jx >= 0) & (jx < nx) & (jy >= 0) & (jy < ny)
        key = np.unique(jf[inb] * (nx * ny) + jy[inb] * nx + jx[inb])
        np.add.at(hits, key % (nx * ny), 1)
    # visits: the cells each scan's beams reach (a beam with no return reaches its reach)
    reach_b = np.where(np.isfinite(rng), rng, reach)
    for k in range(len(rng)):
        d = cells - pose[k, :2]
        r = np.hypot(d[:, 0], d[:, 1])
        near = np.nonzero(r <= reach)[0]
        th = np.arctan2(d[near, 1], d[near, 0]) - pose[k, 2] - ang[k, 0]
        th = np.mod(th, 2 * np.pi)
        step = ang[k, 1] - ang[k, 0] if ang.shape[1] > 1 else 2 * np.pi
        beam = np.round(th / step).astype(np.int64)
        nb = int(np.isfinite(ang[k]).sum())
        inside = beam < nb
        idx = near[inside]
        # a cell half a cell behind the return still counts as reached (the hit cell itself)
        seen = r[idx] <= reach_b[k, beam[inside]] + 0.5 * res
        visits[idx[seen]] += 1
    with np.errstate(invalid="ignore", divide="ignore"):
        frac = np.where(visits > 0, hits / np.maximum(visits, 1), 0.0)
    if rad:
        # a cell next to a return is hit but the beam may stop short of it: only visited
        # cells count
        frac = np.where(visits > 0, frac, 0.0)
    occ = ((frac >= config.occupied_fraction) & (hits >= config.min_hits)).reshape(ny, nx)
    if config.dilation_cells > 0 and occ.any():
        from scipy.ndimage import binary_dilation

        occ = binary_dilation(occ, iterations=config.dilation_cells)
    return OccupancyGrid(lo.astype(float), res, occ)


def background_grids(
    t_s: np.ndarray,
    range_m: np.ndarray,
    angles_rad: np.ndarray,
    sensor_pose: np.ndarray,
    config: BackgroundConfig,
) -> tuple[list[OccupancyGrid], np.ndarray]:
    """The background grid(s) of a log: one (``window_s`` inf) or one per stretch.

    Returns
    -------
    grids : list of OccupancyGrid
    grid_of_scan : (f,) int array
        The grid that filters each scan.
    """
    t = np.asarray(t_s, float)
    if not math.isfinite(config.window_s) or len(t) == 0:
        return ([learn_background(range_m, angles_rad, sensor_pose, config)],
                np.zeros(len(t), np.int64))
    stretch = np.floor((t - t[0]) / config.stretch_s).astype(np.int64)
    grids = []
    for s in range(int(stretch.max()) + 1):
        mid = t[0] + (s + 0.5) * config.stretch_s
        use = np.abs(t - mid) <= config.window_s / 2
        grids.append(learn_background(range_m[use], angles_rad[use], sensor_pose[use], config))
    return grids, stretch
