"""Recorded scans: invalid returns, learned background, the scan person detector."""

from __future__ import annotations

import numpy as np

from fusion.background_grid import BackgroundConfig, background_grids, learn_background
from fusion.bag_reader import ScanLog
from fusion.recorded_lidar import (
    RecordedPerceptionConfig,
    ScanDetectorConfig,
    detect_persons,
    perceive_scans,
)


def _scene(n_scans=80, rate=10.0):
    """A stationary scanner (180 deg, 0.5 deg) before a wall at x = 6.05 m and a walker crossing
    at x = 3 m (two legs), with NaN and max-range beams."""
    ang = np.radians(np.arange(-90, 90.01, 0.5))
    t = 100.0 + np.arange(n_scans) / rate
    rng = np.empty((n_scans, len(ang)))
    for k in range(n_scans):
        with np.errstate(divide="ignore"):
            wall = np.where(np.cos(ang) > 0.05, 6.05 / np.cos(ang), np.inf)
        r = np.where(wall < 10.0, wall, np.inf)
        y = -2.0 + 4.0 * k / n_scans
        for dy in (-0.12, 0.12):  # legs of radius 0.06
            c = np.array([3.0, y + dy])
            d = np.c_[np.cos(ang), np.sin(ang)]
            b = d @ c
            disc = b ** 2 - (c @ c - 0.06 ** 2)
            hit = disc >= 0
            r = np.where(hit, np.minimum(r, b - np.sqrt(np.maximum(disc, 0))), r)
        rng[k] = r
    rng[:, ::37] = np.inf  # dropouts
    return ScanLog(t, rng, np.full(n_scans, ang[0]), np.full(n_scans, ang[1] - ang[0]),
                   np.full(n_scans, 10.0), "laser", "/scan")


def test_background_keeps_the_wall_and_not_the_walker():
    s = _scene()
    grid = learn_background(s.range_m, s.angles_rad(), np.zeros((len(s), 3)),
                            BackgroundConfig(occupied_fraction=0.5))
    assert grid.is_occupied(np.array([[6.05, 0.0], [6.05, 3.0]])).all()
    assert not grid.is_occupied(np.array([[3.0, 0.0], [3.0, -1.0], [3.0, 1.5]])).any()
    grids, which = background_grids(s.t_s, s.range_m, s.angles_rad(), np.zeros((len(s), 3)),
                                    BackgroundConfig(window_s=4.0, stretch_s=2.0))
    assert len(grids) == 4 and list(np.unique(which)) == [0, 1, 2, 3]


def test_detector_pairs_the_legs():
    s = _scene(10)
    xy, fr, _ = s.points()
    near = xy[:, 0] < 5.0
    det = detect_persons(xy[near], fr[near], ScanDetectorConfig())
    assert list(det.n_legs) == [2] * 10
    assert np.allclose(det.xy[:, 0], 3.0 - 0.06 * 0.5, atol=0.06)


def test_the_pipeline_tracks_the_walker_only():
    s = _scene(120)
    cfg = RecordedPerceptionConfig(hit_threshold=10.0)
    res = perceive_scans(s, cfg)
    tr = res.tracks
    assert tr.track_id.nunique() == 1
    k = np.searchsorted(s.t_s, tr.time_s.to_numpy())
    true_y = -2.0 + 4.0 * k / len(s)
    assert np.median(np.hypot(tr.x_m - 3.0, tr.y_m - true_y)) < 0.15
    # the same with the numpy kernels
    res2 = perceive_scans(s, cfg, compiled=False)
    assert np.allclose(res2.tracks[["x_m", "y_m"]], tr[["x_m", "y_m"]])
