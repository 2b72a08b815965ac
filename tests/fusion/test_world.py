"""Clutter placement, leg model, localization error."""

from dataclasses import dataclass, replace

import numpy as np
import pytest
from shapely.geometry import LineString, box

from fusion.config import LidarConfig, LocalizationConfig
from fusion.errors import FusionConfigError
from fusion.lidar import Lidar
from fusion.localization import LocalizationError
from fusion.world import StaticWorld, building_segments, place_clutter


@dataclass
class _Link:
    id: str
    path_id: str
    geometry: LineString


@dataclass
class _Net:
    links: dict


def test_place_clutter_beside_paths_outside_buildings():
    line = LineString([(0, 0), (200, 0)])
    net = _Net({"A->B": _Link("A->B", "A--B", line),
                "B->A": _Link("B->A", "A--B", LineString(line.coords[::-1]))})
    bld = [box(50, 1, 80, 20)]
    c = place_clutter(net, bld, np.random.default_rng(0), density_per_100m=20)
    assert 15 < len(c) < 70  # one path (not two links) x 200 m x 20 / 100 m
    xy = np.r_[c.circles[:, :2], 0.5 * (c.segments[:, :2] + c.segments[:, 2:])]
    off = np.abs(xy[:, 1])
    assert (off >= 1.8 - 1e-9).all() and (off <= 4.0 + 1.0).all()
    assert not any(bld[0].buffer(0.5).contains(__import__("shapely").Point(p)) for p in xy)
    again = place_clutter(net, bld, np.random.default_rng(0), density_per_100m=20)
    np.testing.assert_array_equal(c.circles, again.circles)
    with pytest.raises(FusionConfigError, match="density_per_100m"):
        place_clutter(net, bld, np.random.default_rng(0), density_per_100m=-1)
    assert len(place_clutter((0.0, 0.0, 100.0, 100.0), [], np.random.default_rng(1), 5.0)) > 0


def test_building_segments_face_outwards():
    seg = building_segments([box(0, 0, 2, 1)])
    assert len(seg) == 4
    # Right side of every edge is outside: the centre (1, 0.5) is on the left.
    e = seg[:, 2:] - seg[:, :2]
    rel = np.array([1.0, 0.5]) - seg[:, :2]
    assert (e[:, 0] * rel[:, 1] - e[:, 1] * rel[:, 0] > 0).all()


def test_legs_give_two_blobs():
    cfg = replace(LidarConfig(), body="legs")
    lid = Lidar(cfg)
    p = np.array([[3.0, 0.0]])
    # Walking towards the sensor: the legs are side by side across the line of sight.
    _, lab = lid.measure(np.zeros((1, 2)), np.array([0.0]), StaticWorld.build([]),
                         np.zeros(1, int), p, np.array([[-1.4, 0.0]]), np.zeros(1), None, False)
    hit = (lab[0] == 0).astype(int)
    runs = np.count_nonzero(np.diff(np.r_[0, hit, 0]) == 1)
    assert runs == 2


def test_localization_error_statistics_and_noise_off():
    cfg = LocalizationConfig(sigma_xy_m=0.1, sigma_yaw_deg=1.0, correlation_s=0.5)
    le = LocalizationError(cfg, np.random.default_rng(0))
    errs = []
    for k in range(200):
        g = (np.arange(50) + 50 * k + 1) / 50.0
        e, q = le.sample(g, g[::3] - 0.005)
        errs.append(e)
    e = np.vstack(errs)
    assert e[:, 0].std() == pytest.approx(0.1, rel=0.15)
    assert np.degrees(e[:, 2].std()) == pytest.approx(1.0, rel=0.15)
    off = LocalizationError(cfg, np.random.default_rng(0), noise=False)
    e, q = off.sample(np.arange(1, 5) / 50, np.array([0.03]))
    assert not e.any() and not q.any()
